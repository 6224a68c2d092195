#pragma once
// The line space L_n = P(Lambda^2 R^(n+1)) (Definition 2): a line PQ is the
// bivector p ^ q (Definition 1), and an oriented (n-2)-flat F = r1 ^ ... ^
// r(n-1) is, by the duality of Theorem 2, the hyperplane of the line space
// whose covector h_F satisfies h_F . L = (L ^ F) / I for every bivector L,
// decomposable or not (Sect. 2.5). D = binomial(n+1, 2) is the line space's
// vector dimension: 3, 6, 10, 15 for n = 2..5.
#include <array>
#include <cstddef>

#include "nvis/algebra/products.hpp"
#include "nvis/geometry/point.hpp"

namespace nvis {

template <std::size_t n>
inline constexpr std::size_t line_space_dim = binomial(n + 1, 2);

// The wedge of homogeneous points, in T.
template <class T, std::size_t N, std::size_t K>
KVector<N, K, T> wedge_points(const std::array<std::array<double, N>, K>& pts) {
  if constexpr (K == 1) {
    return to_vector<T>(pts[0]);
  } else {
    std::array<std::array<double, N>, K - 1> head;
    for (std::size_t i = 0; i + 1 < K; ++i) head[i] = pts[i];
    return wedge(wedge_points<T, N, K - 1>(head), to_vector<T>(pts[K - 1]));
  }
}

namespace detail {

// For each bivector blade e_I: the index of the complementary (N-2)-blade
// e_J and the sign s with e_I ^ e_J = s I.
template <std::size_t N>
constexpr auto complement_table() {
  constexpr auto m2 = blade_masks<N, 2>();
  std::array<std::pair<std::size_t, int>, m2.size()> t{};
  const BladeMask full = (1u << N) - 1u;
  for (std::size_t i = 0; i < m2.size(); ++i)
    t[i] = {blade_index<N, N - 2>(full & ~m2[i]), reorder_sign(m2[i], full & ~m2[i])};
  return t;
}

}  // namespace detail

// h_F with h_F . L = (L ^ F) / I, for an (N-2)-vector F.
template <std::size_t N, class T>
std::array<T, binomial(N, 2)> hyperplane_of_flat(const KVector<N, N - 2, T>& f) {
  static constexpr auto table = detail::complement_table<N>();
  std::array<T, binomial(N, 2)> h;
  for (std::size_t i = 0; i < h.size(); ++i) h[i] = table[i].second > 0 ? f.c[table[i].first] : -f.c[table[i].first];
  return h;
}

// The line through two homogeneous points, as a vector of the kernel.
template <class K, std::size_t n>
typename K::template Vec<line_space_dim<n>> line_vec(const HPoint<n>& p, const HPoint<n>& q) {
  return K::template make_vec<line_space_dim<n>>([p, q](auto tag) {
    using T = typename decltype(tag)::type;
    return wedge(to_vector<T>(p), to_vector<T>(q)).c;
  });
}

// The hyperplane of the line space dual to the oriented flat through the
// points (times `orientation`, +1 or -1).
template <class K, std::size_t n>
typename K::template Vec<line_space_dim<n>> flat_vec(const std::array<HPoint<n>, n - 1>& pts, int orientation) {
  return K::template make_vec<line_space_dim<n>>([pts, orientation](auto tag) {
    using T = typename decltype(tag)::type;
    auto h = hyperplane_of_flat<n + 1, T>(wedge_points<T, n + 1, n - 1>(pts));
    if (orientation < 0)
      for (auto& x : h) x = -x;
    return h;
  });
}

// Theorem 1: a nonzero bivector is a line (a 2-blade) iff M ^ M = 0.
template <std::size_t N, class T>
bool is_decomposable(const Bivector<N, T>& m) {
  if constexpr (N < 4) {
    return true;  // every bivector of R^2 and R^3 is a blade
  } else {
    const auto mm = wedge(m, m);
    for (const auto& x : mm.c)
      if (!(x == 0)) return false;
    return true;
  }
}

// Plucker coordinates of a 3-space line in the paper's order (Example 2):
// (xb - xa, yb - ya, zb - za, ya zb - yb za, za xb - zb xa, xa yb - xb ya)
// for a ^ b with a = (xa, ya, za, 1), b = (xb, yb, zb, 1).
template <class T>
std::array<T, 6> plucker(const Bivector<4, T>& l) {
  // Blade order: e01 e02 e03 e12 e13 e23 (index 3 is the homogeneous one).
  return {-l.c[2], -l.c[4], -l.c[5], l.c[3], -l.c[1], l.c[0]};
}

// The permuted inner product of Exercise 3: the Plucker relation
// P0 D3 + P1 D4 + P2 D5 + P3 D0 + P4 D1 + P5 D2, equal to (P ^ D) / I.
template <class T>
T plucker_product(const std::array<T, 6>& p, const std::array<T, 6>& d) {
  return p[0] * d[3] + p[1] * d[4] + p[2] * d[5] + p[3] * d[0] + p[4] * d[1] + p[5] * d[2];
}

}  // namespace nvis
