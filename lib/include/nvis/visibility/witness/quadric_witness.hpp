#pragma once
// Witness candidates aimed at the Pluecker quadric, n = 3, for a certified
// kernel once the centroid family (witness.hpp, exact_witness.hpp) has
// failed. Such a cell holds real lines only in a sliver along the quadric
// q(x) = 0 (x ^ x = q(x) e_0123), far from its vertex centroid. Here two
// points p, r strictly inside the cell with q(p) > 0 > q(r) are found
// exactly (positive combinations of all the balanced vertices: the centroid,
// each vertex pulled toward it, and the extreme point of q on each vertex
// segment pulled toward it); q has one root on the segment between them, and
// a bisection in exact dyadic steps gives bivectors inside the cell ever
// closer to it. Their meets with H_A and H_B, rounded once to doubles, are
// the candidates; the exact test of the rounded line (witness.hpp) decides.
// Finding p and r is by itself the proof of meets_grassmannian
// (grassmann.hpp) that the cell holds real lines in a set of positive
// measure, so it is reported even when no rounded line is accepted.
#include <gmpxx.h>

#include <algorithm>
#include <cstddef>
#include <optional>
#include <vector>

#include "nvis/algebra/products.hpp"
#include "nvis/kernels/budget.hpp"
#include "nvis/visibility/witness/exact_witness.hpp"
#include "nvis/visibility/witness/witness.hpp"

namespace nvis::detail {

using ExactLine3 = ExactVector<6>;

inline mpz_class plucker_form(const ExactLine3& x, const ExactLine3& y) {
  return wedge(Bivector<4, mpz_class>(x), Bivector<4, mpz_class>(y)).c[0];
}

// u x + w y, exactly.
inline ExactLine3 combine_lines(const mpz_class& u, const ExactLine3& x, const mpz_class& w,
                                const ExactLine3& y) {
  ExactLine3 z;
  for (std::size_t i = 0; i < z.size(); ++i) z[i] = u * x[i] + w * y[i];
  return z;
}

// Interior points with q > 0 and with q < 0.
struct SignedPoints {
  std::vector<ExactLine3> positive, negative;
  void add(ExactLine3 x) {
    const int s = sgn(plucker_form(x, x));
    if (s > 0) positive.push_back(std::move(x));
    if (s < 0) negative.push_back(std::move(x));
  }
  bool both() const { return !positive.empty() && !negative.empty(); }
};

// 2^k m x + w sum: the point x (of weight w relative to the m balanced
// vertices) pulled toward the centroid by 2^-k, for k up to 240 (nvis-fuzz
// has cells whose real lines all lie within 2^-60 of their boundary).
inline void add_pulled(SignedPoints& out, const ExactLine3& x, const mpz_class& w, const ExactLine3& sum,
                       std::size_t m) {
  for (unsigned k : {1u, 4u, 12u, 30u, 60u, 120u, 240u}) {
    mpz_class scale = m;
    mpz_mul_2exp(scale.get_mpz_t(), scale.get_mpz_t(), k);
    out.add(combine_lines(scale, x, w, sum));
  }
}

// The extreme point of q on [v_i, v_j], at the weights (q_jj - b, q_ii - b)
// over their sum q_ii + q_jj - 2b, when it lies strictly between them.
inline void add_segment_extreme(SignedPoints& out, const ExactLine3& vi, const ExactLine3& vj,
                                const ExactLine3& sum, std::size_t m) {
  const mpz_class qi = plucker_form(vi, vi), qj = plucker_form(vj, vj), b = plucker_form(vi, vj);
  mpz_class wi = qj - b, wj = qi - b, den = qi + qj - 2 * b;
  if (sgn(den) < 0) {
    wi = -wi;
    wj = -wj;
    den = -den;
  }
  if (sgn(den) == 0 || sgn(wi) <= 0 || sgn(wj) <= 0) return;
  add_pulled(out, combine_lines(wi, vi, wj, vj), den, sum, m);
}

inline SignedPoints signed_points(const std::vector<ExactLine3>& v, const ExactLine3& sum) {
  SignedPoints out;
  out.add(sum);
  for (const auto& x : v) add_pulled(out, x, 1, sum, v.size());
  for (std::size_t i = 0; i < v.size() && !out.both(); ++i) {
    charge_budget(v.size());  // budget.hpp
    for (std::size_t j = i + 1; j < v.size() && !out.both(); ++j)
      add_segment_extreme(out, v[i], v[j], sum, v.size());
  }
  return out;
}

// Bisects q on [p, r] (q(p) > 0 >= q(r)) in 120 dyadic steps; every tenth
// step hands x((D - lo) p + lo r) to `accept`, and stops once it returns
// true.
template <class F>
bool bisect_quadric(const ExactLine3& p, const ExactLine3& r, F accept) {
  mpz_class lo = 0, d = 1;
  for (int step = 1; step <= 120; ++step) {
    charge_budget();  // budget.hpp
    d *= 2;
    lo *= 2;
    const mpz_class mid = lo + 1;
    const ExactLine3 x = combine_lines(d - mid, p, mid, r);
    if (sgn(plucker_form(x, x)) > 0) lo = mid;
    if (step % 10 == 0 && accept(combine_lines(d - lo, p, lo, r))) return true;
  }
  return false;
}

}  // namespace nvis::detail

namespace nvis {

// real: the cell is proven to hold real lines in a set of positive
// measure, by points of both signs of q inside it (the argument of
// grassmann.hpp) or by a real line with rational coordinates strictly
// inside it (an example; its open neighbourhood in the cell meets the
// Grassmannian in an open set). witness: a line with double end points
// strictly inside the cell, when one was found.
struct QuadricSearch {
  bool real = false;
  std::optional<Segment<3>> witness;
};

namespace detail {

template <class K, std::size_t D>
bool contains_exactly(const Cone<D, K>& cell, const ExactVector<D>& x) {
  for (std::size_t i = 0; i < cell.num_facets(); ++i)
    if (sgn(exact_dot<D>(K::exact(cell.facet(i)), x)) <= 0) return false;
  return true;
}

}  // namespace detail

// At most `pairs` sign pairs are bisected; H_A and H_B are oriented as in
// witness_line. The real line through the exact meets of a bisected x with
// H_A and H_B is tested unrounded first: near the root it is x up to a
// factor, so it proves the cell real even where no rounded line fits.
template <class K>
QuadricSearch quadric_witness_line(const LineCone<K, 3>& cell, const Shaft<K, 3>& shaft,
                                   const ShaftPiece<K, 3>& piece, const detail::BalanceFrame<3>& frame,
                                   std::size_t pairs = 4) {
  static_assert(K::certified);
  const auto [ha, hb] = detail::oriented_planes<K, 3>(shaft, piece);
  std::vector<detail::ExactLine3> vertices;
  for (const auto& x : cell.vertices()) vertices.push_back(K::exact(x));
  const auto [v, sum] = detail::balanced_vertices<3>(vertices, frame);
  const detail::SignedPoints s = detail::signed_points(v, sum);
  QuadricSearch out{s.both(), std::nullopt};
  const auto accept = [&](const detail::ExactLine3& x) {
    const ExactVector<4> a = meet_point<Exact, 3>(x, ha), b = meet_point<Exact, 3>(x, hb);
    out.real = out.real || detail::contains_exactly<K, 6>(cell, join<Exact, 3>(a, b));
    out.witness = detail::accepted<K, 3>(cell, detail::nearest_point<3>(a), detail::nearest_point<3>(b));
    return out.witness.has_value();
  };
  for (std::size_t i = 0; i < std::min(pairs, s.positive.size()); ++i)
    for (std::size_t j = 0; j < std::min(pairs, s.negative.size()); ++j)
      if (detail::bisect_quadric(s.positive[i], s.negative[j], accept)) return out;
  return out;
}

}  // namespace nvis
