#pragma once
// Exact rational linear algebra for the independent oracles
// (ppl_reference.hpp, segment_oracle.hpp). It is written apart from nvis's
// kernels and geometry, on GMP's mpq_class alone, so that a test judged by
// an oracle shares no arithmetic with the code it judges. Every double is a
// dyadic rational and converts exactly (mpq_set_d does not round); no
// decision here takes an epsilon.
#include <gmpxx.h>

#include <cstddef>
#include <utility>
#include <vector>

namespace nvis::oracle {

using Rat = mpq_class;
using RatVec = std::vector<Rat>;
using RatMatrix = std::vector<RatVec>;
using IntVec = std::vector<mpz_class>;

template <class Point>
RatVec to_rat(const Point& p) {
  RatVec out;
  for (double x : p) out.emplace_back(x);
  return out;
}

inline Rat dot(const RatVec& a, const RatVec& b) {
  Rat s = 0;
  for (std::size_t i = 0; i < a.size(); ++i) s += a[i] * b[i];
  return s;
}

inline RatVec minus(const RatVec& a, const RatVec& b) {
  RatVec out(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) out[i] = a[i] - b[i];
  return out;
}

// a + t (b - a)
inline RatVec lerp(const RatVec& a, const RatVec& b, const Rat& t) {
  RatVec out(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) out[i] = a[i] + t * (b[i] - a[i]);
  return out;
}

template <class Vec>
bool is_zero(const Vec& v) {
  for (const auto& x : v)
    if (x != 0) return false;
  return true;
}

// Gauss-Jordan elimination in place; returns the pivot column of each
// nonzero row, in order (the rows below them are zero).
inline std::vector<std::size_t> row_reduce(RatMatrix& m, std::size_t cols) {
  std::vector<std::size_t> pivots;
  std::size_t r = 0;
  for (std::size_t c = 0; c < cols && r < m.size(); ++c) {
    std::size_t p = r;
    while (p < m.size() && m[p][c] == 0) ++p;
    if (p == m.size()) continue;
    std::swap(m[p], m[r]);
    const Rat inv = 1 / m[r][c];
    for (auto& x : m[r]) x *= inv;
    for (std::size_t i = 0; i < m.size(); ++i) {
      if (i == r || m[i][c] == 0) continue;
      const Rat f = m[i][c];
      for (std::size_t k = 0; k < cols; ++k) m[i][k] -= f * m[r][k];
    }
    pivots.push_back(c);
    ++r;
  }
  return pivots;
}

inline std::size_t rank(RatMatrix m, std::size_t cols) {
  return row_reduce(m, cols).size();
}

// A basis of {x : m x = 0}, one vector per free column.
inline std::vector<RatVec> kernel(RatMatrix m, std::size_t cols) {
  const auto pivots = row_reduce(m, cols);
  std::vector<bool> is_pivot(cols, false);
  for (std::size_t c : pivots) is_pivot[c] = true;
  std::vector<RatVec> out;
  for (std::size_t f = 0; f < cols; ++f) {
    if (is_pivot[f]) continue;
    RatVec x(cols, Rat(0));
    x[f] = 1;
    for (std::size_t r = 0; r < pivots.size(); ++r) x[pivots[r]] = -m[r][f];
    out.push_back(std::move(x));
  }
  return out;
}

// The primitive integer vector on the ray of v (v != 0): times the lcm of
// the denominators (a power of two for dyadic data), then divided by the
// gcd of the numerators. Two vectors lie on the same ray iff their
// primitive vectors are equal.
inline IntVec primitive(const RatVec& v) {
  mpz_class den = 1, g = 0;
  for (const auto& x : v) mpz_lcm(den.get_mpz_t(), den.get_mpz_t(), x.get_den_mpz_t());
  IntVec out;
  for (const auto& x : v) {
    out.push_back(x.get_num() * (den / x.get_den()));
    mpz_gcd(g.get_mpz_t(), g.get_mpz_t(), out.back().get_mpz_t());
  }
  if (g > 1)
    for (auto& x : out) mpz_divexact(x.get_mpz_t(), x.get_mpz_t(), g.get_mpz_t());
  return out;
}

inline IntVec primitive(IntVec v) {
  mpz_class g = 0;
  for (const auto& x : v) mpz_gcd(g.get_mpz_t(), g.get_mpz_t(), x.get_mpz_t());
  if (g > 1)
    for (auto& x : v) mpz_divexact(x.get_mpz_t(), x.get_mpz_t(), g.get_mpz_t());
  return v;
}

inline mpz_class dot(const IntVec& a, const IntVec& b) {
  mpz_class s = 0;
  for (std::size_t i = 0; i < a.size(); ++i) mpz_addmul(s.get_mpz_t(), a[i].get_mpz_t(), b[i].get_mpz_t());
  return s;
}

}  // namespace nvis::oracle
