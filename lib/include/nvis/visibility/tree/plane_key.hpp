#pragma once
// The hash key of a hyperplane up to a nonzero factor (plane_table.hpp), a
// function of the exact ray alone, so that Filtered and Exact bucket every
// plane alike and every copy of a plane shares its key. It is computed from
// the intervals, and from the exact value only when they cannot tell it.
//
// The key names an index i, the first whose |h_i| exceeds c max_j |h_j|,
// and the ratios h_k / h_i rounded down on the grid 2^-24 shifted by s.
// Every multiple of h, negative ones too, has the same i and ratios. An
// interval decides the key unless the exact value is within its width of a
// boundary: |h_i| = c max |h_j|, or a ratio on the shifted grid. c and s are
// dyadic of full precision, so the exact ratios of grid-like scenes (0, 1,
// 1/2, 1/3, ...), which the exact primitive vector of an earlier key had to
// be computed for, fall on no boundary. Keys of different planes may
// coincide; the table then tells them apart exactly.
#include <gmpxx.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>

#include "nvis/kernels/exact_vector.hpp"
#include "nvis/kernels/interval.hpp"

namespace nvis {

namespace detail {

inline constexpr double key_share = 0.72360679774997897;  // c
inline constexpr double key_shift = 0.31830988618379067;  // s
inline constexpr int key_bits = 24;

struct PlaneKey {
  std::size_t first;
  std::array<std::int64_t, 15> ratio{};
};

// Under a RoundingGuard (rounding upward).
template <std::size_t D>
std::optional<std::size_t> interval_first(const std::array<Interval, D>& v) {
  std::array<double, D> lo, hi;
  double max_lo = 0, max_hi = 0;
  for (std::size_t j = 0; j < D; ++j) {
    lo[j] = v[j].inf() > 0 ? v[j].inf() : (v[j].sup() < 0 ? -v[j].sup() : 0.0);
    hi[j] = std::fmax(-v[j].inf(), v[j].sup());
    max_lo = std::fmax(max_lo, lo[j]);
    max_hi = std::fmax(max_hi, hi[j]);
  }
  const double above = key_share * max_hi;                        // rounded up
  const double below = -(CGAL::IA_opacify(-key_share) * max_lo);  // rounded down
  for (std::size_t k = 0; k < D; ++k) {
    if (lo[k] > above) return k;
    if (!(hi[k] <= below)) return std::nullopt;
  }
  return std::nullopt;
}

// Under a RoundingGuard.
template <std::size_t D>
std::optional<PlaneKey> interval_key(const std::array<Interval, D>& v) {
  if (!all_finite<D>(v)) return std::nullopt;
  const auto first = interval_first<D>(v);
  if (!first) return std::nullopt;
  PlaneKey out{*first};
  for (std::size_t k = 0; k < D; ++k) {
    if (k == *first) {
      out.ratio[k] = std::int64_t(1) << key_bits;
      continue;
    }
    const Interval t = scaled(v[k] / v[*first], std::ldexp(1.0, key_bits)) + Interval(key_shift);
    const double lo = std::floor(t.inf()), hi = std::floor(t.sup());
    if (lo != hi || !std::isfinite(lo)) return std::nullopt;
    out.ratio[k] = static_cast<std::int64_t>(lo);
  }
  return out;
}

// The same key from the exact value.
template <std::size_t D>
PlaneKey exact_key(const ExactVector<D>& v) {
  // c = c_num 2^-53 and s = s_num 2^-54 exactly (c in [1/2, 1), s in [1/4, 1/2)).
  static const mpz_class c_num(std::ldexp(key_share, 53)), s_num(std::ldexp(key_shift, 54));
  mpz_class max = 0;
  for (const auto& x : v)
    if (mpz_cmpabs(x.get_mpz_t(), max.get_mpz_t()) > 0) max = abs(x);
  const mpz_class bound = c_num * max;
  PlaneKey out{0};
  while (out.first + 1 < D && mpz_cmpabs(mpz_class(v[out.first] << 53).get_mpz_t(), bound.get_mpz_t()) <= 0)
    ++out.first;
  const mpz_class& x = v[out.first];
  if (sgn(x) == 0) return out;  // the zero vector: no hyperplane, one key
  const mpz_class den = abs(x) << 54;
  for (std::size_t k = 0; k < D; ++k) {
    if (k == out.first) {
      out.ratio[k] = std::int64_t(1) << key_bits;
      continue;
    }
    // floor(2^24 h_k / h_i + s) = floor((sgn(h_i) h_k 2^78 + s_num |h_i|) / (|h_i| 2^54)).
    mpz_class num = v[k] << (key_bits + 54);
    if (sgn(x) < 0) num = -num;
    num += s_num * abs(x);
    mpz_class q;
    mpz_fdiv_q(q.get_mpz_t(), num.get_mpz_t(), den.get_mpz_t());
    out.ratio[k] = q.get_si();
  }
  return out;
}

inline std::uint64_t hash_key(const PlaneKey& k, std::size_t D) {
  std::uint64_t out = 1469598103934665603ull;
  const auto mix = [&out](std::uint64_t x) { out = (out ^ x) * 1099511628211ull; };
  mix(k.first);
  for (std::size_t i = 0; i < D; ++i) mix(static_cast<std::uint64_t>(k.ratio[i]));
  return out;
}

}  // namespace detail

// The key of h in a certified kernel K.
template <class K, std::size_t D>
std::uint64_t plane_key(const typename K::template Vec<D>& h) {
  static_assert(D <= 15, "the line space of n <= 5 has at most 15 dimensions");
  std::optional<detail::PlaneKey> k;
  {
    RoundingGuard guard;
    k = detail::interval_key<D>(K::enclosure(h));
  }
  if (!k) k = detail::exact_key<D>(K::exact(h));
  return detail::hash_key(*k, D);
}

}  // namespace nvis
