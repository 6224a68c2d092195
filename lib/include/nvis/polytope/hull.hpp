#pragma once
// Cone::hull: the cone spanned by a set of generators (for the minimal
// polytope of Theorem 4, the lines a_i ^ b_j). Its facets are the extreme rays
// of the dual cone {h : h . g >= 0 for every generator g}, found by the double
// description method; the generators that are extreme rays become the
// vertices, zero and redundant ones are dropped, and the edges come from the
// combinatorial adjacency test.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "nvis/kernels/budget.hpp"
#include "nvis/kernels/error.hpp"
#include "nvis/polytope/adjacency.hpp"
#include "nvis/polytope/cone.hpp"
#include "nvis/polytope/double_description.hpp"

namespace nvis {

namespace detail {

template <std::size_t D, class K>
bool is_zero_vec(const typename K::template Vec<D>& v) {
  return K::sign_apply(
             [](auto tag, const auto& a) {
               using T = typename decltype(tag)::type;
               T s = T(0);
               for (const auto& x : a) s += x * x;
               return s;
             },
             v) == Sign::Zero;
}

// The extreme generators: g is extreme iff no other generator (another ray)
// lies on every facet g lies on; of equal facet sets, the first is kept.
inline std::vector<std::uint32_t> extreme_generators(const std::vector<IndexSet>& on,
                                                     const std::vector<std::uint32_t>& live,
                                                     std::size_t num_facets) {
  std::vector<std::uint32_t> out;
  for (std::uint32_t g : live) {
    charge_budget(live.size());  // budget.hpp
    if (on[g].count() == num_facets)
      throw Error(
          "cone.not_pointed",
          "the generators span a cone that contains a line (a generator and its opposite are both in it)");
    bool extreme = true;
    for (std::uint32_t o : live) {
      if (o == g || !on[g].subset_of(on[o])) continue;
      if (!(on[g] == on[o]) || o < g) extreme = false;
    }
    if (extreme) out.push_back(g);
  }
  return out;
}

}  // namespace detail

// The edges among `among` (indices into `on`, their facet sets).
inline std::vector<Edge> combinatorial_edges(const std::vector<IndexSet>& on,
                                             const std::vector<std::uint32_t>& among,
                                             std::size_t min_common) {
  std::size_t width = 0;
  for (std::uint32_t v : among) width = std::max(width, on[v].words() * 64);
  AdjacencyTest test(on, among, width, min_common);
  std::vector<Edge> edges;
  if (among.size() < 2) return edges;
  test.for_each_adjacent([&](std::size_t a, std::size_t b) { edges.push_back({among[a], among[b]}); });
  return edges;
}

template <std::size_t D, class K>
std::vector<Edge> Cone<D, K>::edges() const {
  if (has_edges_) return edges_;
  std::vector<std::uint32_t> all(vertices_.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<std::uint32_t>(i);
  return combinatorial_edges(incidence_, all, D - 2);
}

template <std::size_t D, class K>
Cone<D, K> Cone<D, K>::hull(const std::vector<Vec>& generators) {
  DoubleDescription<D, K> dd;
  std::vector<std::uint32_t> live;
  for (std::size_t k = 0; k < generators.size(); ++k) {
    if (detail::is_zero_vec<D, K>(generators[k])) continue;
    live.push_back(static_cast<std::uint32_t>(k));
    dd.add(generators[k], k);
  }
  if (dd.lineality_dimension() > 0)
    throw Error("cone.not_full_dimensional", "the generators span a subspace of dimension " +
                                                 std::to_string(D - dd.lineality_dimension()) + ", not " +
                                                 std::to_string(D));
  const auto& facets = dd.rays();
  std::vector<IndexSet> on(generators.size(), IndexSet(facets.size()));
  for (std::size_t j = 0; j < facets.size(); ++j)
    dd.tight()[j].for_each([&](std::size_t g) { on[g].insert(j); });
  const auto extreme = detail::extreme_generators(on, live, facets.size());
  std::vector<Vec> vertices;
  std::vector<IndexSet> incidence;
  std::vector<std::uint32_t> index(extreme.size());
  for (std::size_t i = 0; i < extreme.size(); ++i) {
    vertices.push_back(generators[extreme[i]]);
    incidence.push_back(on[extreme[i]]);
    index[i] = static_cast<std::uint32_t>(i);
  }
  auto edges = combinatorial_edges(incidence, index, D >= 2 ? D - 2 : 0);
  return Cone<D, K>(std::move(vertices), std::vector<Vec>(facets.begin(), facets.end()), std::move(incidence),
                    std::move(edges));
}

}  // namespace nvis
