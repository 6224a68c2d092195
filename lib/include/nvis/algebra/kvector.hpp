#pragma once
// KVector<N, G, T>: a homogeneous G-vector of the Grassmann algebra of R^N
// (N = n + 1 for the n-space), with its binomial(N, G) coordinates in fixed
// storage, over any number type T. Dimension and grade are in the type, as in
// GATL, so products are checked at compile time and never allocate.
#include <array>
#include <cstddef>

#include "nvis/algebra/blades.hpp"

namespace nvis {

template <std::size_t N, std::size_t G, class T>
struct KVector {
  static_assert(G <= N, "grade exceeds the dimension");
  static constexpr std::size_t dimension = N;
  static constexpr std::size_t grade = G;
  static constexpr std::size_t size = binomial(N, G);

  std::array<T, size> c;

  // Zero-filled explicitly: number types such as CGAL's Interval_nt leave
  // themselves uninitialized when default-constructed.
  KVector() { c.fill(T(0)); }
  explicit KVector(const std::array<T, size>& v) : c(v) {}

  T& operator[](std::size_t i) { return c[i]; }
  const T& operator[](std::size_t i) const { return c[i]; }

  friend KVector operator+(const KVector& a, const KVector& b) {
    KVector r;
    for (std::size_t i = 0; i < size; ++i) r.c[i] = a.c[i] + b.c[i];
    return r;
  }
  friend KVector operator-(const KVector& a, const KVector& b) {
    KVector r;
    for (std::size_t i = 0; i < size; ++i) r.c[i] = a.c[i] - b.c[i];
    return r;
  }
  friend KVector operator-(const KVector& a) {
    KVector r;
    for (std::size_t i = 0; i < size; ++i) r.c[i] = -a.c[i];
    return r;
  }
  friend KVector operator*(const T& s, const KVector& a) {
    KVector r;
    for (std::size_t i = 0; i < size; ++i) r.c[i] = s * a.c[i];
    return r;
  }
  friend bool operator==(const KVector& a, const KVector& b) { return a.c == b.c; }
};

template <std::size_t N, class T>
using Vector = KVector<N, 1, T>;
template <std::size_t N, class T>
using Bivector = KVector<N, 2, T>;

}  // namespace nvis
