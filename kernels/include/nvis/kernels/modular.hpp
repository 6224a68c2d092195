#pragma once
// A certified zero test for polynomials of input doubles, by evaluation
// modulo primes: the Filtered kernel's stage for exactly degenerate inputs,
// where both floating filters must fail and the exact evaluation is the
// whole cost (docs/kernels.md).
//
// Every double is a dyadic number m 2^e. A polynomial f of inputs with
// "denominator exponent" den (DyadicDen below: the largest power of two a
// monomial divides by) has F = 2^den f(x) an integer, |F| <= 2^den perm(f).
// f(x) is evaluated modulo K primes p_i > 2^61 (2 is invertible, so f(x)
// mod p_i is well defined); if every residue is zero and 2^den perm(f) <
// p_1...p_K, then F, a multiple of p_1...p_K smaller than it, is zero. A
// nonzero residue proves f(x) != 0 but not its sign, which the next stages
// give. Montgomery arithmetic keeps each product to three multiplications.
#include <algorithm>
#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>

#include "nvis/kernels/number_tag.hpp"

namespace nvis {

namespace modular {

using u64 = std::uint64_t;
using u128 = unsigned __int128;

// The largest primes below 2^62: 2^62 - 57, - 87, - 117, - 143.
inline constexpr std::array<u64, 4> primes{0x3fffffffffffffc7ull, 0x3fffffffffffffa9ull, 0x3fffffffffffff8bull,
                                           0x3fffffffffffff71ull};
// Each prime exceeds 2^61, so K of them exceed 2^(61 K).
inline constexpr int bits_per_prime = 61;

struct Prime {
  u64 p, neg_inv, r2;  // p, -p^-1 mod 2^64, 2^128 mod p
};

constexpr Prime make_prime(u64 p) {
  u64 inv = p;  // Newton's iteration: correct to 2^k bits after each step
  for (int i = 0; i < 6; ++i) inv *= 2 - p * inv;
  const u128 r = (static_cast<u128>(1) << 64) % p;
  return {p, ~inv + 1, static_cast<u64>(r * r % p)};
}

inline constexpr std::array<Prime, 4> prime_data{make_prime(primes[0]), make_prime(primes[1]), make_prime(primes[2]),
                                                 make_prime(primes[3])};

// a b R^-1 mod p for a, b < p (R = 2^64).
inline u64 mont_mul(u64 a, u64 b, const Prime& q) {
  const u128 t = static_cast<u128>(a) * b;
  const u64 m = static_cast<u64>(t) * q.neg_inv;
  const u64 u = static_cast<u64>((t + static_cast<u128>(m) * q.p) >> 64);
  return u >= q.p ? u - q.p : u;
}

inline u64 add_mod(u64 a, u64 b, u64 p) {
  const u64 s = a + b;
  return s >= p ? s - p : s;
}

inline u64 sub_mod(u64 a, u64 b, u64 p) { return a >= b ? a - b : a + p - b; }

// x = m 2^e with m odd (or x = 0, m = 0): the exact dyadic form of a double.
struct Dyadic {
  u64 m;
  int e;
  bool negative;
};

inline Dyadic split(double x) {
  const u64 bits = std::bit_cast<u64>(x);
  const bool negative = (bits >> 63) != 0;
  const int biased = static_cast<int>((bits >> 52) & 0x7ff);
  u64 m = bits & ((u64{1} << 52) - 1);
  int e = -1074;
  if (biased != 0) {
    m |= u64{1} << 52;
    e = biased - 1075;
  }
  if (m == 0) return {0, 0, false};
  const int tz = std::countr_zero(m);
  return {m >> tz, e + tz, negative};
}

inline constexpr int min_exp = -1074, max_exp = 1024;

// 2^e R^2 mod p for every exponent of a double, so that one Montgomery
// product turns an odd mantissa m into the Montgomery form of m 2^e.
inline const std::array<u64, max_exp - min_exp + 1>& pow2_table(std::size_t prime) {
  static const auto tables = [] {
    std::array<std::array<u64, max_exp - min_exp + 1>, 4> t{};
    for (std::size_t k = 0; k < 4; ++k) {
      const Prime& q = prime_data[k];
      t[k][static_cast<std::size_t>(-min_exp)] = q.r2;
      for (int e = 1; e <= max_exp; ++e)
        t[k][static_cast<std::size_t>(e - min_exp)] = add_mod(t[k][static_cast<std::size_t>(e - 1 - min_exp)],
                                                              t[k][static_cast<std::size_t>(e - 1 - min_exp)], q.p);
      for (int e = -1; e >= min_exp; --e) {
        const u64 x = t[k][static_cast<std::size_t>(e + 1 - min_exp)];
        t[k][static_cast<std::size_t>(e - min_exp)] = (x & 1) ? static_cast<u64>((static_cast<u128>(x) + q.p) >> 1) : x >> 1;
      }
    }
    return t;
  }();
  return tables[prime];
}

}  // namespace modular

// The denominator exponent of a polynomial's value: inputs m 2^e give
// max(0, -e), products add, sums take the larger.
struct DyadicDen {
  int den = 0;

  DyadicDen() = default;
  DyadicDen(double x)  // NOLINT: implicit by design, like a double
      : den(std::max(0, -modular::split(x).e)) {}

  friend DyadicDen operator+(DyadicDen a, DyadicDen b) { return from(std::max(a.den, b.den)); }
  friend DyadicDen operator-(DyadicDen a, DyadicDen b) { return from(std::max(a.den, b.den)); }
  friend DyadicDen operator-(DyadicDen a) { return a; }
  friend DyadicDen operator*(DyadicDen a, DyadicDen b) { return from(a.den + b.den); }
  DyadicDen& operator+=(DyadicDen b) { return *this = *this + b; }
  DyadicDen& operator-=(DyadicDen b) { return *this = *this - b; }
  DyadicDen& operator*=(DyadicDen b) { return *this = *this * b; }

 private:
  static DyadicDen from(int d) {
    DyadicDen r;
    r.den = d;
    return r;
  }
};

// A value modulo the first K primes, in Montgomery form.
template <std::size_t K>
struct Residues {
  static_assert(K >= 1 && K <= 4);
  std::array<modular::u64, K> r{};

  Residues() = default;
  Residues(double x) {  // NOLINT: implicit by design, like a double
    const modular::Dyadic d = modular::split(x);
    if (d.m == 0) return;
    for (std::size_t k = 0; k < K; ++k) {
      const auto& q = modular::prime_data[k];
      const modular::u64 v =
          modular::mont_mul(d.m, modular::pow2_table(k)[static_cast<std::size_t>(d.e - modular::min_exp)], q);
      r[k] = d.negative && v != 0 ? q.p - v : v;
    }
  }

  friend Residues operator+(const Residues& a, const Residues& b) {
    Residues s;
    for (std::size_t k = 0; k < K; ++k) s.r[k] = modular::add_mod(a.r[k], b.r[k], modular::primes[k]);
    return s;
  }
  friend Residues operator-(const Residues& a, const Residues& b) {
    Residues s;
    for (std::size_t k = 0; k < K; ++k) s.r[k] = modular::sub_mod(a.r[k], b.r[k], modular::primes[k]);
    return s;
  }
  friend Residues operator-(const Residues& a) { return Residues() - a; }
  friend Residues operator*(const Residues& a, const Residues& b) {
    Residues s;
    for (std::size_t k = 0; k < K; ++k) s.r[k] = modular::mont_mul(a.r[k], b.r[k], modular::prime_data[k]);
    return s;
  }
  Residues& operator+=(const Residues& b) { return *this = *this + b; }
  Residues& operator-=(const Residues& b) { return *this = *this - b; }
  Residues& operator*=(const Residues& b) { return *this = *this * b; }

  bool is_zero() const {
    for (auto x : r)
      if (x != 0) return false;
    return true;
  }
};

// True when f(x) is certainly zero: every residue vanishes and |2^den f| is
// below the primes' product. `perm_bits` bounds log2 of f's permanent (as
// the static filter computed it); false means "not shown zero".
template <class F>
bool modular_zero(F& f, int perm_bits) {
  const int bits = perm_bits + f(As<DyadicDen>{}).den;
  if (bits < 2 * modular::bits_per_prime) return f(As<Residues<2>>{}).is_zero();
  if (bits < 4 * modular::bits_per_prime) return f(As<Residues<4>>{}).is_zero();
  return false;
}

}  // namespace nvis
