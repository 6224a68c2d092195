#pragma once
// The interface every arithmetic kernel K provides, as a concept, so that a
// kernel that drifts from it fails at its definition, not deep inside a
// split. The members (kernels.hpp has what each means):
//   K::name, K::certified
//   K::sign(f)                  sign of a polynomial f(As<T>) of input doubles
//   K::Vec<D>                   a vector of R^D (a line, a hyperplane, a ray)
//   K::make_vec<D>(f)           a vector from a polynomial map of input doubles
//   K::apply<DOut>(f, vecs...)  a vector from a polynomial map of vectors
//   K::sign_apply(f, vecs...)   sign of a polynomial of vectors
//   K::sign_dot(a, b)           sign of the inner product
//   K::sign_dots<D>(h, vs, out) sign_dot(h, v) for each v of a span
//   K::combine(h, r1, r2)       (h.r1) r2 - (h.r2) r1: where h cuts r1 r2
//   K::combine_all<D>(h, count, ends, table), only when uses_support<K>:
//                               combine(h, ends(c)) for every c, each told
//                               row c of table, the hyperplanes it lies on
//                               (support.hpp)
//   K::add, K::negate, K::approx
// The polynomials are generic lambdas over a number type; the concept
// probes them at one dimension (3) with the polynomials below, which is
// where a missing or misspelled member shows.
#include <array>
#include <concepts>
#include <cstddef>
#include <span>

#include "nvis/kernels/number_tag.hpp"
#include "nvis/kernels/sign.hpp"

namespace nvis {

namespace kernel_probe {

inline constexpr std::size_t D = 3;

// x0 * x1 - 1 over the kernel's number type: a degree-2 polynomial.
struct Scalar {
  template <class Tag>
  auto operator()(Tag) const {
    using T = typename Tag::type;
    return T(0.5) * T(2.0) - T(1.0);
  }
};

struct Vector {
  template <class Tag>
  auto operator()(Tag) const {
    using T = typename Tag::type;
    return std::array<T, D>{T(1.0), T(0.0), T(-1.0)};
  }
};

// The inner product of two vectors, and a vector of two vectors.
struct Dot {
  template <class Tag, class V>
  auto operator()(Tag, const V& a, const V& b) const {
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  }
};

struct Sum {
  template <class Tag, class V>
  auto operator()(Tag, const V& a, const V& b) const {
    return V{a[0] + b[0], a[1] + b[1], a[2] + b[2]};
  }
};

}  // namespace kernel_probe

template <class K>
concept Kernel = requires(const typename K::template Vec<kernel_probe::D>& v,
                          std::span<const typename K::template Vec<kernel_probe::D>> vs,
                          std::span<Sign> out) {
  { K::name } -> std::convertible_to<const char*>;
  { K::certified } -> std::convertible_to<bool>;
  { K::sign(kernel_probe::Scalar{}) } -> std::same_as<Sign>;
  {
    K::template make_vec<kernel_probe::D>(kernel_probe::Vector{})
    } -> std::same_as<std::remove_cvref_t<decltype(v)>>;
  {
    K::template apply<kernel_probe::D>(kernel_probe::Sum{}, v, v)
    } -> std::same_as<std::remove_cvref_t<decltype(v)>>;
  { K::sign_apply(kernel_probe::Dot{}, v, v) } -> std::same_as<Sign>;
  { K::template sign_dot<kernel_probe::D>(v, v) } -> std::same_as<Sign>;
  K::template sign_dots<kernel_probe::D>(v, vs, out);
  { K::template combine<kernel_probe::D>(v, v, v) } -> std::same_as<std::remove_cvref_t<decltype(v)>>;
  { K::template add<kernel_probe::D>(v, v) } -> std::same_as<std::remove_cvref_t<decltype(v)>>;
  { K::template negate<kernel_probe::D>(v) } -> std::same_as<std::remove_cvref_t<decltype(v)>>;
  { K::template approx<kernel_probe::D>(v) } -> std::same_as<std::array<double, kernel_probe::D>>;
};

}  // namespace nvis
