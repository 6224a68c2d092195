#pragma once
// A cone of a certified kernel in a form independent of storage order:
// vertices and facets as sorted primitive exact vectors, incidences and
// edges renumbered accordingly. Two cones are combinatorially and
// geometrically the same iff their canonical forms are equal.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <numeric>
#include <utility>
#include <vector>

#include "nvis/kernels/exact_vector.hpp"
#include "nvis/polytope/cone.hpp"

namespace nvis::fuzz {

template <std::size_t D>
struct CanonicalCone {
  std::vector<ExactVector<D>> vertices, facets;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> incidences;  // (vertex, facet)
  std::vector<Edge> edges;
  friend bool operator==(const CanonicalCone&, const CanonicalCone&) = default;
};

// order[i] = the storage index of the i-th smallest vector; rank is its inverse.
template <std::size_t D, class K>
std::vector<std::uint32_t> sorted_order(const std::vector<typename K::template Vec<D>>& v) {
  std::vector<std::uint32_t> order(v.size());
  std::iota(order.begin(), order.end(), 0u);
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return K::exact(v[a]) < K::exact(v[b]); });
  return order;
}

inline std::vector<std::uint32_t> inverse(const std::vector<std::uint32_t>& order) {
  std::vector<std::uint32_t> rank(order.size());
  for (std::uint32_t i = 0; i < order.size(); ++i) rank[order[i]] = i;
  return rank;
}

template <std::size_t D, class K>
CanonicalCone<D> canonical(const Cone<D, K>& c) {
  CanonicalCone<D> out;
  const auto vo = sorted_order<D, K>(c.vertices()), fo = sorted_order<D, K>(c.facets());
  const auto vr = inverse(vo), fr = inverse(fo);
  for (auto i : vo) out.vertices.push_back(K::exact(c.vertex(i)));
  for (auto j : fo) out.facets.push_back(K::exact(c.facet(j)));
  for (std::size_t v = 0; v < c.num_vertices(); ++v)
    c.facets_of(v).for_each([&](std::size_t f) { out.incidences.push_back({vr[v], fr[f]}); });
  for (const Edge& e : c.edges()) {
    Edge r{vr[e[0]], vr[e[1]]};
    if (r[0] > r[1]) std::swap(r[0], r[1]);
    out.edges.push_back(r);
  }
  std::sort(out.incidences.begin(), out.incidences.end());
  std::sort(out.edges.begin(), out.edges.end());
  return out;
}

}  // namespace nvis::fuzz
