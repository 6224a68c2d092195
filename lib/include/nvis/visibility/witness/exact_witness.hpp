#pragma once
// Witness candidates computed exactly, for a certified kernel once every
// double candidate of witness.hpp has failed. The double path rounds the
// cell's vertices and H_A, H_B with one common power-of-two scaling each
// (Exact::approx), which flushes a coordinate below about 2^-60 of the
// largest to zero. On frames with per-axis scales 2^-60 .. 2^60, or far from
// the origin, the flushed coordinates are the ones that matter (a plane of
// A rounded to the plane at infinity, for one), and no double candidate
// lands in the cell: half of nvis-fuzz's visibility scenes ended in
// visibility.undecided that way (docs/fuzzing.md).
//
// Here the candidates are the same family (the vertex centroid and points
// between it and each vertex) built from the exact vertices, each first
// scaled by a power of two to a common size in a balanced affine frame, so
// that no vertex dominates the centroid. They are met exactly with H_A and
// H_B, and each affine coordinate is rounded once to the nearest double.
// Everything depends on the exact values and the input doubles only, so
// every certified kernel tries the same candidates; the exact test of the
// rounded line in witness.hpp decides.
#include <gmpxx.h>
#include <mpfr.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <optional>
#include <utility>
#include <vector>

#include "nvis/visibility/shaft/line_maps.hpp"

namespace nvis::detail {

// The binary exponent of q rounded to the nearest double (0 for q = 0).
inline long exponent_of(const mpq_class& q) {
  if (sgn(q) == 0) return 0;
  mpfr_t x;
  mpfr_init2(x, 53);
  mpfr_set_q(x, q.get_mpq_t(), MPFR_RNDN);
  const long e = static_cast<long>(mpfr_get_exp(x));
  mpfr_clear(x);
  return e;
}

// The nearest double of num / den (den != 0), ties to even; +-inf past the
// double range.
inline double nearest_double(const mpz_class& num, const mpz_class& den) {
  mpq_class q(num, den);
  q.canonicalize();
  mpfr_t f;
  mpfr_init2(f, 53);
  mpfr_set_q(f, q.get_mpq_t(), MPFR_RNDN);
  const double d = mpfr_get_d(f, MPFR_RNDN);
  mpfr_clear(f);
  return d;
}

// The affine point of an exact homogeneous point, each coordinate rounded
// to the nearest double; none at infinity or out of range.
template <std::size_t n>
std::optional<Point<n>> nearest_point(const ExactVector<n + 1>& x) {
  if (sgn(x[n]) == 0) return std::nullopt;
  Point<n> p;
  for (std::size_t i = 0; i < n; ++i) p[i] = nearest_double(x[i], x[n]);
  if (!is_finite<n>(p)) return std::nullopt;
  return p;
}

// The affine map x -> S (x - t) of the balanced frame, t the first vertex of
// A and S a power of two per axis bringing the faces' extent on that axis to
// about 1, as its action on bivectors: lift[mr][kl] = T_mk T_rl - T_rk T_ml
// for T its homogeneous matrix. A positive combination of the cell's
// vertices balanced there is a positive combination of the same vertices
// here, so the frame chooses candidates and never decides.
template <std::size_t n>
struct BalanceFrame {
  static constexpr std::size_t D = line_space_dim<n>;
  std::array<std::array<mpq_class, D>, D> lift{};
};

template <std::size_t n>
std::array<std::array<mpq_class, n + 1>, n + 1> balance_matrix(const std::vector<Point<n>>& a,
                                                               const std::vector<Point<n>>& b) {
  std::array<std::array<mpq_class, n + 1>, n + 1> T{};
  const Point<n>& t = a.front();
  for (std::size_t k = 0; k < n; ++k) {
    const mpq_class tk(t[k]);
    mpq_class top = 0;
    for (const auto* face : {&a, &b})
      for (const auto& p : *face) top = std::max<mpq_class>(top, abs(mpq_class(p[k]) - tk));
    const long e = exponent_of(top);
    mpq_class s = 1;
    if (e > 0) mpq_div_2exp(s.get_mpq_t(), s.get_mpq_t(), static_cast<mp_bitcnt_t>(e));
    if (e < 0) mpq_mul_2exp(s.get_mpq_t(), s.get_mpq_t(), static_cast<mp_bitcnt_t>(-e));
    T[k][k] = s;
    T[k][n] = -s * tk;
  }
  T[n][n] = 1;
  return T;
}

template <std::size_t n>
BalanceFrame<n> balance_frame(const std::vector<Point<n>>& a, const std::vector<Point<n>>& b) {
  const auto T = balance_matrix<n>(a, b);
  BalanceFrame<n> f;
  std::size_t kl = 0;
  for (std::size_t k = 0; k <= n; ++k)
    for (std::size_t l = k + 1; l <= n; ++l, ++kl) {
      std::size_t mr = 0;
      for (std::size_t m = 0; m <= n; ++m)
        for (std::size_t r = m + 1; r <= n; ++r, ++mr) f.lift[mr][kl] = T[m][k] * T[r][l] - T[r][k] * T[m][l];
    }
  return f;
}

// The exponent of the largest coordinate of the bivector v in the frame.
template <std::size_t n>
long balanced_exponent(const ExactVector<line_space_dim<n>>& v, const BalanceFrame<n>& f) {
  mpq_class top = 0;
  for (const auto& row : f.lift) {
    mpq_class x = 0;
    for (std::size_t kl = 0; kl < row.size(); ++kl)
      if (sgn(v[kl]) != 0 && sgn(row[kl]) != 0) x += row[kl] * v[kl];
    top = std::max<mpq_class>(top, abs(x));
  }
  return exponent_of(top);
}

// The vertices scaled by powers of two to a common size in the frame, and
// their sum.
template <std::size_t n>
std::pair<std::vector<ExactVector<line_space_dim<n>>>, ExactVector<line_space_dim<n>>> balanced_vertices(
    const std::vector<ExactVector<line_space_dim<n>>>& vertices, const BalanceFrame<n>& frame) {
  std::vector<long> e;
  for (const auto& x : vertices) e.push_back(balanced_exponent<n>(x, frame));
  const long top = e.empty() ? 0 : *std::max_element(e.begin(), e.end());
  std::pair<std::vector<ExactVector<line_space_dim<n>>>, ExactVector<line_space_dim<n>>> out{};
  for (std::size_t j = 0; j < vertices.size(); ++j) {
    ExactVector<line_space_dim<n>> y;
    for (std::size_t i = 0; i < y.size(); ++i) {
      mpz_mul_2exp(y[i].get_mpz_t(), vertices[j][i].get_mpz_t(), static_cast<mp_bitcnt_t>(top - e[j]));
      out.second[i] += y[i];
    }
    out.first.push_back(std::move(y));
  }
  return out;
}

// The candidates: the balanced centroid c and the points (1 - t) c + t v
// for t = 1/2, 1/4, 3/4, 9/10 and each balanced vertex v (positive
// multiples of them).
template <std::size_t n>
std::vector<ExactVector<line_space_dim<n>>> exact_witness_candidates(
    const std::vector<ExactVector<line_space_dim<n>>>& vertices, const BalanceFrame<n>& frame) {
  const auto [v, sum] = balanced_vertices<n>(vertices, frame);
  const long m = static_cast<long>(v.size());
  std::vector<ExactVector<line_space_dim<n>>> out{sum};
  // t = k / q: q m ((1 - t) sum / m + t v) = (q - k) sum + k m v.
  constexpr std::pair<long, long> ts[] = {{1, 2}, {1, 4}, {3, 4}, {9, 10}};
  for (const auto& [k, q] : ts)
    for (const auto& x : v) {
      ExactVector<line_space_dim<n>> y;
      for (std::size_t i = 0; i < y.size(); ++i) y[i] = (q - k) * sum[i] + (k * m) * x[i];
      out.push_back(std::move(y));
    }
  return out;
}

}  // namespace nvis::detail
