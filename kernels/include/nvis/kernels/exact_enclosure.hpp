#pragma once
// A tight interval enclosure of a positive multiple of an exact integer
// vector. Once a Filtered vector's exact value is known, later predicates and
// constructions start from this enclosure instead of the interval that a
// chain of constructions has widened, so fewer of them fall back to exact
// arithmetic (measured in docs/benchmarks.md).
#include <gmpxx.h>

#include <array>
#include <cmath>
#include <cstddef>

#include "nvis/kernels/exact_vector.hpp"
#include "nvis/kernels/interval.hpp"

namespace nvis {

namespace detail {

// The nearest doubles below and above z (mpz_get_d truncates toward zero).
inline double round_down(const mpz_class& z) {
  const double d = z.get_d();
  return mpz_cmp_d(z.get_mpz_t(), d) == 0 || sgn(z) > 0 ? d : std::nextafter(d, -HUGE_VAL);
}

inline double round_up(const mpz_class& z) {
  const double d = z.get_d();
  return mpz_cmp_d(z.get_mpz_t(), d) == 0 || sgn(z) < 0 ? d : std::nextafter(d, HUGE_VAL);
}

}  // namespace detail

// The integers are first shifted right to at most 61 bits (floor for the
// lower bound, ceiling for the upper: the enclosure stays valid), then
// scaled by a power of two, which is exact since no result is subnormal.
template <std::size_t D>
std::array<Interval, D> enclosure(const ExactVector<D>& e) {
  const long bits = static_cast<long>(bit_length<D>(e));
  const long shift = bits > 61 ? bits - 61 : 0;
  std::array<Interval, D> v;
  for (std::size_t i = 0; i < D; ++i) {
    mpz_class lo = e[i], hi = e[i];
    if (shift > 0) {
      mpz_fdiv_q_2exp(lo.get_mpz_t(), lo.get_mpz_t(), static_cast<mp_bitcnt_t>(shift));
      mpz_cdiv_q_2exp(hi.get_mpz_t(), hi.get_mpz_t(), static_cast<mp_bitcnt_t>(shift));
    }
    const int scale = -static_cast<int>(bits - shift);
    v[i] = Interval(std::ldexp(detail::round_down(lo), scale), std::ldexp(detail::round_up(hi), scale));
  }
  return v;
}

}  // namespace nvis
