#pragma once
// The cone spanned by a set of generators as a list of pointed cones whose
// union it is. The minimal polytope of two faces that overlap on the flat
// H_A ^ H_B (docs/minimal-polytope.md) spans a cone C containing lines of that
// flat with both orientations, so C contains a linear subspace L (its
// lineality space) and is no polytope of the oriented projective line space.
// A generator in L is recognized exactly: it lies on every facet of C (every
// extreme ray of the dual cone, whose orthogonal complement is L), and such
// generators span L. With a basis g_1..g_k of L taken among them, y_i(x) =
// g_i . x maps L onto R^k; the k + 1 cones of the fan of a simplex (rays e_1,
// ..., e_k, -(e_1 + ... + e_k)) are pointed and cover R^k, so the parts of C
// where y(x) lies in one of them are pointed, full-dimensional, and cover C.
#include <cstddef>
#include <vector>

#include "nvis/kernels/error.hpp"
#include "nvis/polytope/cone.hpp"
#include "nvis/polytope/double_description.hpp"

namespace nvis {

// The facets of cone(gens) (the extreme rays of its dual cone) and the
// nonzero generators that lie on all of them, i.e. in its lineality space.
template <std::size_t D, class K>
struct ConeFacets {
  std::vector<typename K::template Vec<D>> facets, lineality;
};

template <std::size_t D, class K>
ConeFacets<D, K> cone_facets(const std::vector<typename K::template Vec<D>>& gens) {
  DoubleDescription<D, K> dd;
  std::vector<std::size_t> live;
  for (std::size_t k = 0; k < gens.size(); ++k) {
    if (detail::is_zero_vec<D, K>(gens[k])) continue;
    live.push_back(k);
    dd.add(gens[k], k);
  }
  if (dd.lineality_dimension() > 0)
    throw Error("cone.not_full_dimensional", "the generators do not span the whole line space");
  ConeFacets<D, K> out{dd.rays(), {}};
  for (std::size_t k : live) {
    bool on_all = true;
    for (const auto& t : dd.tight()) on_all = on_all && t.contains(k);
    if (on_all) out.lineality.push_back(gens[k]);
  }
  return out;
}

// A linearly independent subset spanning the same space: a vector is kept
// when it lowers the dimension of the common kernel of those kept so far.
template <std::size_t D, class K>
std::vector<typename K::template Vec<D>> basis_of(const std::vector<typename K::template Vec<D>>& vs) {
  DoubleDescription<D, K> dd;
  std::vector<typename K::template Vec<D>> out;
  for (std::size_t k = 0; k < vs.size(); ++k) {
    const std::size_t before = dd.lineality_dimension();
    dd.add(vs[k], k);
    if (dd.lineality_dimension() < before) out.push_back(vs[k]);
  }
  return out;
}

// The constraints y(x) in fan cone j: y >= 0 for j = k; otherwise y_j <= 0
// and y_i >= y_j for every i != j (y_j is the least coordinate).
template <std::size_t D, class K>
std::vector<typename K::template Vec<D>> fan_constraints(const std::vector<typename K::template Vec<D>>& g,
                                                         std::size_t j) {
  if (j == g.size()) return g;
  std::vector<typename K::template Vec<D>> out{K::negate(g[j])};
  for (std::size_t i = 0; i < g.size(); ++i)
    if (i != j) out.push_back(K::add(g[i], K::negate(g[j])));
  return out;
}

// The pointed cone {x : c . x >= 0 for every constraint c}.
template <std::size_t D, class K>
Cone<D, K> cone_of_constraints(const std::vector<typename K::template Vec<D>>& cs) {
  DoubleDescription<D, K> dd;
  for (std::size_t k = 0; k < cs.size(); ++k) dd.add(cs[k], k);
  if (dd.lineality_dimension() > 0) throw Error("cone.not_pointed", "a part of the fan still contains a line");
  return Cone<D, K>::hull(dd.rays());
}

// Pointed cones whose union is cone(gens): cone(gens) itself when it is
// pointed, otherwise its k + 1 fan parts, in the order of fan_constraints.
template <std::size_t D, class K>
void pointed_pieces(const std::vector<typename K::template Vec<D>>& gens, std::vector<Cone<D, K>>& out) {
  // hull() reports a generator on every facet (the same exact criterion), so
  // a pointed cone costs one double description.
  try {
    out.push_back(Cone<D, K>::hull(gens));
    return;
  } catch (const Error& e) {
    if (e.rule() != "cone.not_pointed") throw;
  }
  const auto f = cone_facets<D, K>(gens);
  if (f.lineality.empty()) throw Error("cone.not_pointed", "hull() and cone_facets() disagree on pointedness");
  const auto basis = basis_of<D, K>(f.lineality);
  for (std::size_t j = 0; j <= basis.size(); ++j) {
    auto cs = f.facets;
    const auto extra = fan_constraints<D, K>(basis, j);
    cs.insert(cs.end(), extra.begin(), extra.end());
    out.push_back(cone_of_constraints<D, K>(cs));
  }
}

}  // namespace nvis
