#pragma once
// The static filter's number type: a double value carried together with the
// same expression evaluated on absolute values (its "permanent") and the
// depth of the expression tree. For an expression of +, -, x evaluated in
// round-to-nearest without underflow or overflow, |fl(f) - f| <= gamma_d *
// perm(f) with gamma_d = d u / (1 - d u) (Higham, Accuracy and Stability,
// Sect. 3.1), so a value whose magnitude exceeds that bound has a certain
// sign. An input outside [2^-120, 2^120] (other than zero) gets an infinite
// permanent, which makes the bound useless and sends the predicate to the
// next stage: inside that range a polynomial of degree <= 8 has no monomial
// that underflows or overflows, so the bound is rigorous (docs/kernels.md).
#include <algorithm>
#include <array>
#include <cstddef>
#include <cmath>
#include <limits>

namespace nvis {

// True when the static filter may be used on an input value.
inline bool perm_safe_input(double x) {
  const double a = std::fabs(x);
  return a == 0 || (a >= 0x1p-120 && a <= 0x1p120);
}

struct PermDouble {
  double v = 0;  // the value, rounded
  double p = 0;  // the permanent, rounded
  int d = 0;     // depth: roundings any input has gone through
  int deg = 0;   // degree: input factors in a monomial

  PermDouble() = default;
  PermDouble(double x)  // NOLINT: implicit by design, like a double
      : v(x), p(perm_safe_input(x) ? std::fabs(x) : std::numeric_limits<double>::infinity()), d(0), deg(1) {}
  PermDouble(double v_, double p_, int d_, int deg_) : v(v_), p(p_), d(d_), deg(deg_) {}

  friend PermDouble operator+(const PermDouble& a, const PermDouble& b) {
    return {a.v + b.v, a.p + b.p, std::max(a.d, b.d) + 1, std::max(a.deg, b.deg)};
  }
  friend PermDouble operator-(const PermDouble& a, const PermDouble& b) {
    return {a.v - b.v, a.p + b.p, std::max(a.d, b.d) + 1, std::max(a.deg, b.deg)};
  }
  friend PermDouble operator-(const PermDouble& a) { return {-a.v, a.p, a.d, a.deg}; }
  friend PermDouble operator*(const PermDouble& a, const PermDouble& b) {
    return {a.v * b.v, a.p * b.p, std::max(a.d, b.d) + 1, a.deg + b.deg};
  }
  PermDouble& operator+=(const PermDouble& b) { return *this = *this + b; }
  PermDouble& operator-=(const PermDouble& b) { return *this = *this - b; }
  PermDouble& operator*=(const PermDouble& b) { return *this = *this * b; }

  // The certified bound on |fl(f) - f|, inflated to cover the rounding of
  // p itself (p was computed with the same d roundings, so the exact
  // permanent is at most p / (1 - gamma_d)). The factors for small depths
  // are tabulated (the same expression, evaluated once in round-to-nearest)
  // because the two divisions cost more than the rest of a 4x4 filter.
  static constexpr double bound_factor(int d) {
    constexpr double u = std::numeric_limits<double>::epsilon() / 2;
    const double du = d * u;
    const double gamma = du / (1 - du);
    return gamma / (1 - gamma) * (1 + 4 * u);
  }

  double error_bound() const {
    if (deg > 8) return std::numeric_limits<double>::infinity();  // outside the proven range
    static constexpr auto table = [] {
      std::array<double, 64> t{};
      for (int i = 0; i < 64; ++i) t[static_cast<std::size_t>(i)] = bound_factor(i);
      return t;
    }();
    return (d < 64 ? table[static_cast<std::size_t>(d)] : bound_factor(d)) * p;
  }
};

}  // namespace nvis
