#pragma once
// A full-dimensional pointed polyhedral cone of R^D: a convex polytope of the
// oriented projective space P(R^D), such as a set of lines in the line space
// (D = binomial(n+1, 2), Sect. 3.2). It keeps what the split needs: vertices
// (extreme rays), inward facet normals and the vertex-facet incidences; the
// edges where they come at no cost (hull(), and split() in D = 3), else they
// are derived from the incidences on request, since a split needs only the
// edges it cuts (split.hpp); the full face lattice is derived on request
// (lattice.hpp).
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "nvis/kernels/sign.hpp"
#include "nvis/polytope/adjacency.hpp"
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
  Cone(std::vector<Vec> vertices, std::vector<Vec> facets, std::vector<IndexSet> incidence,
       std::vector<Edge> edges)
      : vertices_(std::move(vertices)),
        facets_(std::move(facets)),
        incidence_(std::move(incidence)),
        edges_(std::move(edges)),
        has_edges_(true) {}
  // Without its edges: edges() derives them.
  Cone(std::vector<Vec> vertices, std::vector<Vec> facets, std::vector<IndexSet> incidence)
      : vertices_(std::move(vertices)), facets_(std::move(facets)), incidence_(std::move(incidence)) {}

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
  // Are the edges stored? stored_edges() is empty unless they are.
  bool has_edges() const { return has_edges_; }
  const std::vector<Edge>& stored_edges() const { return edges_; }

  // The edges (pairs of adjacent vertices, lower index first): the stored
  // ones, or those the combinatorial adjacency test accepts.
  std::vector<Edge> edges() const {
    if (has_edges_) return edges_;
    std::vector<Edge> out;
    if (vertices_.size() < 2) return out;
    std::vector<std::uint32_t> all(vertices_.size());
    for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<std::uint32_t>(i);
    AdjacencyTest test(incidence_, all, facets_.size(), D - 2);
    test.for_each_adjacent([&](std::size_t a, std::size_t b) {
      out.push_back({static_cast<std::uint32_t>(a), static_cast<std::uint32_t>(b)});
    });
    return out;
  }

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
  bool has_edges_ = false;
};

}  // namespace nvis

#include "nvis/polytope/hull.hpp"
