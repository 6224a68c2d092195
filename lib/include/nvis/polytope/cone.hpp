#pragma once
// A full-dimensional pointed polyhedral cone of R^D: a convex polytope of the
// oriented projective space P(R^D), such as a set of lines in the line space
// (D = binomial(n+1, 2), Sect. 3.2). It keeps what the split needs: vertices
// (extreme rays), inward facet normals, the vertex-facet incidences and the
// edges; the full face lattice is derived on request (lattice.hpp). Built by
// hull() (hull.hpp) or split() (split.hpp).
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "nvis/kernels/sign.hpp"
#include "nvis/polytope/index_set.hpp"

namespace nvis {

using Edge = std::array<std::uint32_t, 2>;

template <std::size_t D, class K>
class Cone {
 public:
  using Kernel = K;
  using Vec = typename K::template Vec<D>;
  static constexpr std::size_t dimension = D;

  Cone() = default;
  // `incidence[i]`: the facets vertex i lies on.
  Cone(std::vector<Vec> vertices, std::vector<Vec> facets, std::vector<IndexSet> incidence, std::vector<Edge> edges)
      : vertices_(std::move(vertices)),
        facets_(std::move(facets)),
        incidence_(std::move(incidence)),
        edges_(std::move(edges)) {}

  static Cone hull(const std::vector<Vec>& generators);

  std::size_t num_vertices() const { return vertices_.size(); }
  const Vec& vertex(std::size_t i) const { return vertices_[i]; }
  const std::vector<Vec>& vertices() const { return vertices_; }
  std::size_t num_facets() const { return facets_.size(); }
  const Vec& facet(std::size_t j) const { return facets_[j]; }
  const std::vector<Vec>& facets() const { return facets_; }
  bool incident(std::size_t vertex, std::size_t facet) const { return incidence_[vertex].contains(facet); }
  const IndexSet& facets_of(std::size_t vertex) const { return incidence_[vertex]; }
  const std::vector<IndexSet>& incidence() const { return incidence_; }
  const std::vector<Edge>& edges() const { return edges_; }

  // Is x in the closed cone (every facet's inequality holds)?
  bool contains(const Vec& x) const {
    for (const auto& f : facets_)
      if (K::sign_dot(f, x) == Sign::Negative) return false;
    return true;
  }

  // Is x in the interior?
  bool contains_strictly(const Vec& x) const {
    for (const auto& f : facets_)
      if (K::sign_dot(f, x) != Sign::Positive) return false;
    return true;
  }

 private:
  std::vector<Vec> vertices_;
  std::vector<Vec> facets_;
  std::vector<IndexSet> incidence_;
  std::vector<Edge> edges_;
};

}  // namespace nvis

#include "nvis/polytope/hull.hpp"
