#pragma once
// The cone spanned by a set of generators as a list of pointed cones whose
// union it is. The minimal polytope of two faces that overlap on the flat
// H_A ^ H_B (docs/minimal-polytope.md) spans a cone C containing lines of that
// flat with both orientations, so C contains a linear subspace L (its
// lineality space) and is no polytope of the oriented projective line space.
// A generator in L is recognized exactly: it lies on every facet of C (every
// extreme ray of the dual cone, whose orthogonal complement is L), and such
// generators span L. With a basis b_1..b_k of L taken among them, the k + 1
// cones of the simplex fan with rays b_1, ..., b_k, -(b_1 + ... + b_k) are
// pointed and cover L; C is C' + L with C' the orthogonal projection of C onto
// the complement of L, a pointed cone, so the cones C' + (fan cone j) are
// pointed, full-dimensional, inside C, and cover it.
#include <cstddef>
#include <vector>

#include "nvis/kernels/error.hpp"
#include "nvis/kernels/sign.hpp"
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

// The pointed cone {x : c . x >= 0 for every constraint c}.
template <std::size_t D, class K>
Cone<D, K> cone_of_constraints(const std::vector<typename K::template Vec<D>>& cs) {
  DoubleDescription<D, K> dd;
  for (std::size_t k = 0; k < cs.size(); ++k) dd.add(cs[k], k);
  if (dd.lineality_dimension() > 0)
    throw Error("cone.not_pointed", "the constraints leave a line in the cone");
  return Cone<D, K>::hull(dd.rays());
}

// The part of x orthogonal to the mutually orthogonal vectors `ortho`:
// combine(o, o, x) = (o . o) x - (o . x) o removes x's component along o
// (a positive multiple of x minus its projection; no division).
template <std::size_t D, class K>
typename K::template Vec<D> orthogonal_part(const std::vector<typename K::template Vec<D>>& ortho,
                                            typename K::template Vec<D> x) {
  for (const auto& o : ortho)
    if (K::sign_dot(o, x) != Sign::Zero) x = K::combine(o, o, x);
  return x;
}

// Gram-Schmidt without division: mutually orthogonal vectors spanning the
// span of the basis `b`.
template <std::size_t D, class K>
std::vector<typename K::template Vec<D>> orthogonal_basis(const std::vector<typename K::template Vec<D>>& b) {
  std::vector<typename K::template Vec<D>> out;
  for (const auto& v : b) out.push_back(orthogonal_part<D, K>(out, v));
  return out;
}

// The rays of fan cone j of the simplex fan with rays b[0..k-1] and
// -(b[0] + ... + b[k-1]): for j < k every ray but b[j], for j = k the basis.
template <std::size_t D, class K>
std::vector<typename K::template Vec<D>> fan_rays(const std::vector<typename K::template Vec<D>>& b,
                                                  std::size_t j) {
  if (j == b.size()) return b;
  auto sum = b[0];
  for (std::size_t i = 1; i < b.size(); ++i) sum = K::add(sum, b[i]);
  std::vector<typename K::template Vec<D>> out{K::negate(sum)};
  for (std::size_t i = 0; i < b.size(); ++i)
    if (i != j) out.push_back(b[i]);
  return out;
}

// Pointed cones whose union is cone(gens): cone(gens) itself when it is
// pointed, otherwise its k + 1 fan parts, negative side of b_1 first. The
// cone is C + L with C its orthogonal projection onto the complement of L (a
// pointed cone), so fan part j is C + fan cone j, spanned by the projected
// generators and the fan's rays: a hull of at most |gens| + k generators.
// (Intersecting the cone's facets with fan half-spaces instead, by a double
// description of those constraints, let Double's inconsistent signs grow its
// rays past any practical bound: tests/test_fuzz_regressions.cpp.)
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
  if (f.lineality.empty())
    throw Error("cone.not_pointed", "hull() and cone_facets() disagree on pointedness");
  const auto basis = basis_of<D, K>(f.lineality);
  const auto ortho = orthogonal_basis<D, K>(basis);
  std::vector<typename K::template Vec<D>> projected;
  for (const auto& g : gens) projected.push_back(orthogonal_part<D, K>(ortho, g));
  for (std::size_t j = 0; j <= basis.size(); ++j) {
    auto part = projected;
    const auto rays = fan_rays<D, K>(basis, j);
    part.insert(part.end(), rays.begin(), rays.end());
    out.push_back(Cone<D, K>::hull(part));
  }
}

}  // namespace nvis
