#pragma once
// Points of the n-space: Cartesian doubles, whose exact values are the input.
// Homogeneous form (x1..xn, 1) in R^(n+1); points at infinity (w = 0) and the
// origin of R^(n+1)'s basis vectors are homogeneous points too.
#include <array>
#include <cmath>
#include <cstddef>

#include "nvis/algebra/kvector.hpp"

namespace nvis {

template <std::size_t n>
using Point = std::array<double, n>;

template <std::size_t n>
using HPoint = std::array<double, n + 1>;

template <std::size_t n>
HPoint<n> homogeneous(const Point<n>& p) {
  HPoint<n> h;
  for (std::size_t i = 0; i < n; ++i) h[i] = p[i];
  h[n] = 1.0;
  return h;
}

// The basis vector e_k of R^(n+1), as a homogeneous point.
template <std::size_t n>
HPoint<n> basis_point(std::size_t k) {
  HPoint<n> h{};
  h[k] = 1.0;
  return h;
}

template <class T, std::size_t N>
Vector<N, T> to_vector(const std::array<double, N>& h) {
  Vector<N, T> v;
  for (std::size_t i = 0; i < N; ++i) v.c[i] = T(h[i]);
  return v;
}

template <std::size_t n>
bool is_finite(const Point<n>& p) {
  for (double x : p)
    if (!std::isfinite(x)) return false;
  return true;
}

}  // namespace nvis
