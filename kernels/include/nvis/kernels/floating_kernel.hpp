#pragma once
// A kernel that evaluates everything in one floating-point type and trusts the
// result: Double (T = double) and Mpfr<bits> are instances. Fast; may answer
// wrongly near degeneracies; that is what it is for (the stability benchmarks
// count how often).
#include <array>
#include <cmath>
#include <cstddef>
#include <optional>
#include <span>

#include "nvis/kernels/kernel.hpp"
#include "nvis/kernels/number_tag.hpp"
#include "nvis/kernels/sign.hpp"

namespace nvis {

template <class T, class Name>
struct FloatingKernel {
  using Number = T;
  static constexpr const char* name = Name::value;
  static constexpr bool certified = false;

  template <std::size_t D>
  using Vec = std::array<T, D>;

  template <class F>
  static Sign sign(F&& f) {
    return sign_of(f(As<T>{}));
  }

  template <std::size_t D, class F>
  static Vec<D> make_vec(F&& f) {
    return normalized<D>(f(As<T>{}));
  }

  // A polynomial map of kernel vectors: f(As<T>{}, std::array<T, Ds>...)
  // returns std::array<T, DOut>.
  template <std::size_t DOut, class F, std::size_t... Ds>
  static Vec<DOut> apply(F f, const Vec<Ds>&... in) {
    return normalized<DOut>(f(As<T>{}, in...));
  }

  // The sign of a polynomial of kernel vectors: f(As<T>{}, arrays...) -> T.
  template <class F, std::size_t... Ds>
  static Sign sign_apply(F f, const Vec<Ds>&... in) {
    return sign_of(f(As<T>{}, in...));
  }

  // sign_apply when its first, cheap stage decides (always, here).
  template <class F, std::size_t... Ds>
  static std::optional<Sign> cheap_sign_apply(F f, const Vec<Ds>&... in) {
    return sign_apply(f, in...);
  }

  template <std::size_t D>
  static T dot(const Vec<D>& a, const Vec<D>& b) {
    T s = 0;
    for (std::size_t i = 0; i < D; ++i) s += a[i] * b[i];
    return s;
  }

  template <std::size_t D>
  static Sign sign_dot(const Vec<D>& a, const Vec<D>& b) {
    return sign_of(dot<D>(a, b));
  }

  // sign_dot(h, v) for every v (one call per classification of a split).
  template <std::size_t D>
  static void sign_dots(const Vec<D>& h, std::span<const Vec<D>> vs, std::span<Sign> out) {
    for (std::size_t i = 0; i < vs.size(); ++i) out[i] = sign_dot<D>(h, vs[i]);
  }

  // (h.r1) r2 - (h.r2) r1, rescaled by a power of two so that chains of
  // constructions neither overflow nor underflow (rays are defined up to a
  // positive factor, and a power-of-two scaling is exact).
  template <std::size_t D>
  static Vec<D> combine(const Vec<D>& h, const Vec<D>& r1, const Vec<D>& r2) {
    const T c1 = dot<D>(h, r1);
    const T c2 = dot<D>(h, r2);
    Vec<D> out;
    for (std::size_t i = 0; i < D; ++i) out[i] = c1 * r2[i] - c2 * r1[i];
    return normalized<D>(out);
  }

  template <std::size_t D>
  static Vec<D> add(const Vec<D>& a, const Vec<D>& b) {
    Vec<D> out;
    for (std::size_t i = 0; i < D; ++i) out[i] = a[i] + b[i];
    return normalized<D>(out);
  }

  template <std::size_t D>
  static Vec<D> negate(const Vec<D>& a) {
    Vec<D> out;
    for (std::size_t i = 0; i < D; ++i) out[i] = -a[i];
    return out;
  }

  template <std::size_t D>
  static std::array<double, D> approx(const Vec<D>& a) {
    std::array<double, D> out;
    for (std::size_t i = 0; i < D; ++i) out[i] = static_cast<double>(a[i]);
    return out;
  }

  template <std::size_t D>
  static Vec<D> normalized(Vec<D> v) {
    using std::fabs;
    using std::frexp;
    using std::ldexp;
    T m = 0;
    for (const auto& x : v) {
      const T a = fabs(x);
      if (a > m) m = a;
    }
    if (!(m > 0)) return v;
    int e = 0;
    frexp(m, &e);
    for (auto& x : v) x = ldexp(x, -e);
    return v;
  }
};

struct DoubleName {
  static constexpr const char* value = "double";
};

// Plain IEEE double.
using Double = FloatingKernel<double, DoubleName>;

static_assert(Kernel<Double>);

}  // namespace nvis
