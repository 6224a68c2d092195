#pragma once
// The linear maps between the n-space and its line space that the
// visibility structure needs, each a polynomial map of kernel vectors
// (K::apply), so every later sign is decided by the kernel's certified
// predicates:
//   meet_covector(alpha, omega)  the line-space covector of the (n-2)-flat
//                                H_alpha ^ H_omega: h . (p ^ q) =
//                                alpha(p) omega(q) - alpha(q) omega(p)
//   through_point(h, p)          h restricted to the lines x ^ p through p:
//                                u . x = h . (x ^ p), a covector of R^(n+1)
//   meet_point(L, alpha)         the point where L meets H_alpha, linear in L
//                                (for L = p ^ q it is alpha(p) q - alpha(q) p)
// Line coordinates are the bivector blades e_i ^ e_j, i < j, in
// lexicographic order (geometry/line_space.hpp).
#include <array>
#include <cstddef>
#include <utility>

#include "nvis/algebra/blades.hpp"
#include "nvis/kernels/exact.hpp"
#include "nvis/polytope/minimal_polytope.hpp"

namespace nvis {

namespace detail {

// (i, j) of each bivector blade of R^N, in blade order.
template <std::size_t N>
constexpr std::array<std::pair<std::size_t, std::size_t>, binomial(N, 2)> blade_pairs() {
  std::array<std::pair<std::size_t, std::size_t>, binomial(N, 2)> out{};
  std::size_t k = 0;
  for (BladeMask m : blade_masks<N, 2>()) {
    const std::size_t i = static_cast<std::size_t>(std::countr_zero(m));
    const std::size_t j = static_cast<std::size_t>(std::countr_zero(m & (m - 1)));
    out[k++] = {i, j};
  }
  return out;
}

}  // namespace detail

template <class K, std::size_t n>
LineVec<K, n> meet_covector(const HVec<K, n>& alpha, const HVec<K, n>& omega) {
  return K::template apply<line_space_dim<n>>(
      [](auto, const auto& a, const auto& w) {
        using T = std::decay_t<decltype(a[0])>;
        constexpr auto pairs = detail::blade_pairs<n + 1>();
        std::array<T, line_space_dim<n>> h;
        for (std::size_t k = 0; k < pairs.size(); ++k) {
          const auto [i, j] = pairs[k];
          h[k] = T(a[i] * w[j]) - T(a[j] * w[i]);
        }
        return h;
      },
      alpha, omega);
}

template <class K, std::size_t n>
HVec<K, n> through_point(const LineVec<K, n>& h, const HVec<K, n>& p) {
  return K::template apply<n + 1>(
      [](auto, const auto& c, const auto& q) {
        using T = std::decay_t<decltype(c[0])>;
        constexpr auto pairs = detail::blade_pairs<n + 1>();
        std::array<T, n + 1> u;
        for (auto& x : u) x = T(0);
        // h . (x ^ q) = sum over i < j of c_ij (x_i q_j - x_j q_i).
        for (std::size_t k = 0; k < pairs.size(); ++k) {
          const auto [i, j] = pairs[k];
          u[i] += T(c[k] * q[j]);
          u[j] -= T(c[k] * q[i]);
        }
        return u;
      },
      h, p);
}

template <class K, std::size_t n>
HVec<K, n> meet_point(const LineVec<K, n>& l, const HVec<K, n>& alpha) {
  return K::template apply<n + 1>(
      [](auto, const auto& m, const auto& a) {
        using T = std::decay_t<decltype(m[0])>;
        constexpr auto pairs = detail::blade_pairs<n + 1>();
        std::array<T, n + 1> x;
        for (auto& v : x) v = T(0);
        // x_j = sum_i alpha_i L_ij with L antisymmetric.
        for (std::size_t k = 0; k < pairs.size(); ++k) {
          const auto [i, j] = pairs[k];
          x[j] += T(a[i] * m[k]);
          x[i] -= T(a[j] * m[k]);
        }
        return x;
      },
      l, alpha);
}

// The homogeneous point (p, 1) as a kernel vector.
template <class K, std::size_t n>
HVec<K, n> point_vec(const Point<n>& p) {
  return hpoint_vec<K, n>(homogeneous<n>(p));
}

// The nearest doubles of a kernel vector (after a common power-of-two
// scaling). With `canonical`, a certified kernel rounds its exact value, so
// Filtered and Exact print the same doubles (the protocol's exact ==
// filtered); otherwise Filtered may round its interval, which is faster.
template <class K, std::size_t D>
std::array<double, D> rounded(const typename K::template Vec<D>& v, bool canonical) {
  if constexpr (K::certified) {
    if (canonical) return Exact::approx<D>(K::exact(v));
  }
  return K::approx(v);
}

template <class K, std::size_t D>
Sign sign_of_coordinate(const typename K::template Vec<D>& v, std::size_t i) {
  return K::sign_apply([i](auto, const auto& a) { return a[i]; }, v);
}

}  // namespace nvis
