#pragma once
// The non-minimal polytope of earlier work, a baseline for the benchmarks
// (not for users): the half-spaces of Theorem 3 for the boundary flats of
// both faces, each oriented so that the lines from A to B are on its
// non-negative side (the unique orientation of Sect. 4.3.3), and the
// half-space of the flat H_A ^ H_B, all cut out of a big initial simplex cone
// by repeated Bajaj-Pascucci splits, as Nirenstein et al. (2002) and Mora et
// al. (2005) split a bounding polytope of Plucker space by the edges'
// hyperplanes. The initial simplex is the cone over the simplex
// {|psi_m| x_k >= -M (k != m), |psi_m| sum_(k != m) x_k <= M} of the chart
// psi(x) = 1, with
// psi the sum of all these constraints, so it contains every line a_i ^ b_j
// once M (a power of two) is large enough, which is checked exactly.
// Defined for regular pairs and for boundary pairs with no line a_i ^ b_j
// inside H_A ^ H_B (where psi vanishes); docs/minimal-polytope.md.
#include <cmath>
#include <cstddef>
#include <vector>

#include "nvis/geometry/line_space.hpp"
#include "nvis/kernels/error.hpp"
#include "nvis/polytope/minimal_polytope.hpp"
#include "nvis/polytope/pointed_pieces.hpp"
#include "nvis/polytope/split.hpp"

namespace nvis {

namespace detail {

// h oriented so that no generator is on its negative side (Sect. 4.3.3).
template <std::size_t D, class K>
typename K::template Vec<D> oriented_to(const typename K::template Vec<D>& h,
                                        const std::vector<typename K::template Vec<D>>& gens) {
  for (const auto& g : gens) {
    const Sign s = K::sign_dot(h, g);
    if (s == Sign::Positive) return h;
    if (s == Sign::Negative) return K::negate(h);
  }
  return h;
}

// M psi + |psi_m| e_k (k < D), or M psi - |psi_m| sum_(k != m) e_k for
// k == D: homogeneous of degree 1 in psi (`sigma` is the sign of psi_m), so
// every representative of psi gives the same hyperplane, as the kernels
// require.
template <std::size_t D, class K>
typename K::template Vec<D> box_constraint(const typename K::template Vec<D>& psi, double M, std::size_t k,
                                           std::size_t m, int sigma) {
  return K::template apply<D>(
      [M, k, m, sigma](auto, const auto& p) {
        auto r = p;
        const auto unit = p[m] * sigma;
        for (std::size_t i = 0; i < D; ++i) {
          r[i] = p[i] * M;
          if (k == D && i != m) r[i] = r[i] - unit;
        }
        if (k < D) r[k] = r[k] + unit;
        return r;
      },
      psi);
}

template <std::size_t D, class K>
std::vector<typename K::template Vec<D>> initial_simplex(
    const typename K::template Vec<D>& psi, const std::vector<typename K::template Vec<D>>& gens) {
  // The first coordinate where psi is not zero (an exact sign, so every
  // certified kernel picks the same one).
  std::size_t m = 0;
  const auto coordinate = [&psi](std::size_t i) {
    return K::sign_apply([i](auto, const auto& p) { return p[i]; }, psi);
  };
  while (m + 1 < D && coordinate(m) == Sign::Zero) ++m;
  const int sigma = to_int(coordinate(m));
  for (double M = 1;; M *= 2) {
    std::vector<typename K::template Vec<D>> cs;
    for (std::size_t k = 0; k <= D; ++k)
      if (k != m) cs.push_back(box_constraint<D, K>(psi, M, k, m, sigma));
    bool inside = true;
    for (const auto& c : cs)
      for (const auto& g : gens) inside = inside && K::sign_dot(c, g) != Sign::Negative;
    if (inside) return cs;
    if (M > 0x1p900) throw Error("nonminimal.bound", "no bounding simplex found for the lines a_i ^ b_j");
  }
}

}  // namespace detail

// The non-minimal polytope of one regular or boundary pair (vertex lists).
template <class K, std::size_t n>
LineCone<K, n> nonminimal_pair(const Face<n>& A, const Face<n>& B, const std::vector<HVec<K, n>>& a,
                               const std::vector<HVec<K, n>>& b) {
  constexpr std::size_t D = line_space_dim<n>;
  const auto gens = line_generators<K, n>(a, b);
  std::vector<LineVec<K, n>> hs;
  for (const Face<n>* f : {&A, &B})
    for (const auto& flat : f->boundary)
      hs.push_back(detail::oriented_to<D, K>(flat_vec<K, n>(flat.points, 1), gens));
  // The flat H_A ^ H_B as a hyperplane of the line space: the 2-form
  // c_A ^ c_B of the two hyperplane covectors, zero exactly on the lines
  // meeting the flat.
  const auto meet = join<K, n>(hyperplane_covector<K, n>(A), hyperplane_covector<K, n>(B));
  hs.push_back(detail::oriented_to<D, K>(meet, gens));
  LineVec<K, n> psi = hs.front();
  for (std::size_t i = 1; i < hs.size(); ++i) psi = K::add(psi, hs[i]);
  for (const auto& g : gens)
    if (K::sign_dot(psi, g) != Sign::Positive)
      throw Error("nonminimal.unsupported", "a line a_i ^ b_j lies in the flat H_A ^ H_B; no bounding chart");
  auto cone = cone_of_constraints<D, K>(detail::initial_simplex<D, K>(psi, gens));
  for (const auto& h : hs) {
    auto s = split(cone, h);
    if (!s.positive) throw Error("nonminimal.empty", "a Theorem 3 half-space left nothing of the simplex");
    cone = std::move(*s.positive);
  }
  return cone;
}

// One non-minimal polytope per regular/boundary pair of minimal_polytope.
template <class K, std::size_t n>
std::vector<LineCone<K, n>> nonminimal_polytope(const Face<n>& A, const Face<n>& B) {
  std::vector<LineCone<K, n>> out;
  for (const auto& [a, b] : regular_pairs<K, n>(A, B, classify<K, n>(A, B)))
    out.push_back(nonminimal_pair<K, n>(A, B, a, b));
  return out;
}

}  // namespace nvis
