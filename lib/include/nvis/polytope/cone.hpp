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
#include <string>
#include <vector>

#include "nvis/kernels/error.hpp"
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
        has_edges_(true) {
    check();
  }
  // Without its edges: edges() derives them.
  Cone(std::vector<Vec> vertices, std::vector<Vec> facets, std::vector<IndexSet> incidence)
      : vertices_(std::move(vertices)), facets_(std::move(facets)), incidence_(std::move(incidence)) {
    check();
  }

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
  // (Defined in hull.hpp, beside combinatorial_edges.)
  std::vector<Edge> edges() const;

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
  // The split and the adjacency test index bit rows by these numbers, so a
  // cone built by hand with an incidence past its facets, or an edge past
  // its vertices, is refused here rather than read out of bounds there.
  void check() const {
    if (incidence_.size() != vertices_.size())
      throw Error("cone.incidence", "a cone needs one facet set per vertex (" +
                                        std::to_string(incidence_.size()) + " sets for " +
                                        std::to_string(vertices_.size()) + " vertices)");
    for (const IndexSet& on : incidence_)
      if (on.reaches(facets_.size()))
        throw Error("cone.incidence", "a vertex lies on a facet the cone does not have (it has " +
                                          std::to_string(facets_.size()) + " facets)");
    for (const Edge& e : edges_)
      if (e[0] >= vertices_.size() || e[1] >= vertices_.size() || e[0] == e[1])
        throw Error("cone.edge", "an edge must join two distinct vertices of the cone");
  }

  std::vector<Vec> vertices_;
  std::vector<Vec> facets_;
  std::vector<IndexSet> incidence_;
  std::vector<Edge> edges_;
  bool has_edges_ = false;
};

}  // namespace nvis

#include "nvis/polytope/hull.hpp"
