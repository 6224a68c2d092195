#pragma once
// The JSON form of a polytope of the line space in the answers of
// `minimal_polytope` and `split` (PROTOCOL.md): its vertex count and its
// f-vector, from vertices (dimension 0) up to facets.
#include <nlohmann/json.hpp>

#include "nvis/polytope/cone.hpp"
#include "nvis/polytope/lattice.hpp"

namespace nvis::query {

template <std::size_t D, class K>
nlohmann::json polytope_json(const Cone<D, K>& c) {
  return {{"vertices", c.num_vertices()}, {"f_vector", f_vector(c)}};
}

}  // namespace nvis::query
