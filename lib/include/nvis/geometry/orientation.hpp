#pragma once
// The one input-level predicate: the sign of the determinant of N homogeneous
// vectors of R^N, computed as the exterior product h1 ^ h2 ^ ... ^ hN on the
// pseudoscalar (Property 2). `side` of a line PQ against an (n-2)-flat
// R1..R(n-1) is orientation(P, Q, R1, ..., R(n-1)), the protocol's `side`.
//
// Speed (docs/kernels.md): when every row is an affine point (last
// coordinate 1), the determinant equals (-1)^(N-1) det(r_i - r_0), one
// dimension less (75 instead of 186 products for N = 6); and the exterior
// products are unrolled at compile time, each output blade's first term
// assigned rather than added to a zero, which matters for exact number types.
#include <array>
#include <cmath>
#include <cstddef>
#include <optional>
#include <utility>

#include "nvis/algebra/products.hpp"
#include "nvis/geometry/point.hpp"
#include "nvis/kernels/error.hpp"
#include "nvis/kernels/perm_double.hpp"
#include "nvis/kernels/sign.hpp"

namespace nvis {

namespace detail {

// The terms of (G-vector) ^ (1-vector) in R^M, grouped by output blade.
template <std::size_t M, std::size_t G>
constexpr auto row_wedge_terms() {
  auto t = wedge_table<M, G, 1>();
  for (std::size_t i = 1; i < t.size(); ++i)
    for (std::size_t j = i; j > 0 && t[j - 1].k > t[j].k; --j) std::swap(t[j - 1], t[j]);
  return t;
}

template <std::size_t M, std::size_t G>
inline constexpr auto row_wedge = row_wedge_terms<M, G>();

template <std::size_t M, std::size_t G, std::size_t I, class T>
void row_wedge_term(std::array<T, binomial(M, G + 1)>& r, const std::array<T, binomial(M, G)>& a,
                    const std::array<T, M>& row) {
  constexpr auto e = row_wedge<M, G>[I];
  if constexpr (I == 0 || row_wedge<M, G>[I == 0 ? 0 : I - 1].k != e.k) {
    if constexpr (e.s > 0)
      r[e.k] = a[e.i] * row[e.j];
    else
      r[e.k] = -(a[e.i] * row[e.j]);
  } else {
    if constexpr (e.s > 0)
      r[e.k] += a[e.i] * row[e.j];
    else
      r[e.k] -= a[e.i] * row[e.j];
  }
}

template <std::size_t M, std::size_t G, class T, std::size_t... I>
std::array<T, binomial(M, G + 1)> wedge_row(const std::array<T, binomial(M, G)>& a,
                                            const std::array<T, M>& row, std::index_sequence<I...>) {
  std::array<T, binomial(M, G + 1)> r;
  (row_wedge_term<M, G, I>(r, a, row), ...);
  return r;
}

// The coordinates of r_0 ^ ... ^ r_(G-1) wedged with the remaining rows.
template <std::size_t M, std::size_t G, class T>
T wedge_rest(const std::array<T, binomial(M, G)>& acc, const std::array<std::array<T, M>, M>& rows) {
  if constexpr (G == M) {
    return acc[0];
  } else {
    constexpr std::size_t terms = row_wedge<M, G>.size();
    return wedge_rest<M, G + 1, T>(wedge_row<M, G>(acc, rows[G], std::make_index_sequence<terms>{}), rows);
  }
}

template <class T, std::size_t M>
T unrolled_determinant(const std::array<std::array<T, M>, M>& rows) {
  return wedge_rest<M, 1, T>(rows[0], rows);
}

template <std::size_t N>
bool all_affine(const std::array<std::array<double, N>, N>& rows) {
  for (const auto& r : rows)
    if (r[N - 1] != 1.0) return false;
  return true;
}

}  // namespace detail

// The determinant of the rows, in the number type T.
template <class T, std::size_t N>
T determinant(const std::array<std::array<double, N>, N>& rows) {
  if constexpr (N >= 2) {
    if (detail::all_affine<N>(rows)) {
      std::array<T, N - 1> base;  // converted once: conversions cost in exact and modular types
      for (std::size_t j = 0; j + 1 < N; ++j) base[j] = T(rows[0][j]);
      std::array<std::array<T, N - 1>, N - 1> d;
      for (std::size_t i = 0; i + 1 < N; ++i)
        for (std::size_t j = 0; j + 1 < N; ++j) d[i][j] = T(rows[i + 1][j]) - base[j];
      const T det = detail::unrolled_determinant<T, N - 1>(d);
      return (N - 1) % 2 == 0 ? det : T(-det);
    }
  }
  std::array<std::array<T, N>, N> t;
  for (std::size_t i = 0; i < N; ++i)
    for (std::size_t j = 0; j < N; ++j) t[i][j] = T(rows[i][j]);
  return detail::unrolled_determinant<T, N>(t);
}

namespace detail {

// A semi-static filter for affine rows (CGAL's static filters for
// orientation): the double determinant of the differences, and a bound on
// its error from the column maxima, so no per-operation bookkeeping. The
// expression is the one PermDouble bounds (same operations, depth
// M(M+1)/2 for the unrolled M x M wedge of differences), and its permanent
// is at most M! times the product over columns of max_i (|r_ij| + |r_0j|);
// the factor (1 + 2^-40) covers the roundings of that product. Valid under
// PermDouble's conditions: every input in [2^-120, 2^120] or zero.
// Returns Zero when it cannot decide.
template <std::size_t N>
Sign column_filter(const std::array<std::array<double, N>, N>& rows) {
  constexpr std::size_t M = N - 1;
  std::array<double, M> col{};
  std::array<std::array<double, M>, M> d;
  bool safe = true;  // branch-free: the test is on every input
  auto ok = [](double a) { return (a <= 0x1p120) & ((a >= 0x1p-120) | (a == 0)); };
  for (std::size_t j = 0; j < M; ++j) {
    const double a0 = std::fabs(rows[0][j]);
    safe &= ok(a0);
    for (std::size_t i = 1; i < N; ++i) {
      const double a = std::fabs(rows[i][j]);
      safe &= ok(a);
      const double s = a + a0;
      col[j] = s > col[j] ? s : col[j];
      d[i - 1][j] = rows[i][j] - rows[0][j];
    }
  }
  if (!safe) return Sign::Zero;
  double perm = 1;
  for (std::size_t j = 0; j < M; ++j) perm *= col[j] * static_cast<double>(j + 1);
  constexpr int depth = static_cast<int>(M * (M + 1) / 2);
  const double bound = PermDouble::bound_factor(depth) * perm * (1 + 0x1p-40);
  // determinant<double, N>'s value, from the differences already made.
  const double det = M % 2 == 0 ? unrolled_determinant<double, M>(d) : -unrolled_determinant<double, M>(d);
  if (det > bound) return Sign::Positive;
  if (det < -bound) return Sign::Negative;
  return Sign::Zero;
}

}  // namespace detail

namespace detail {

// The row of `rows` that is a basis vector e_k with k < N - 1 (a direction
// of the n-space, such as a face's off-plane point) while every other row
// is an affine point, with that k; nullopt when there is no such row.
template <std::size_t N>
std::optional<std::pair<std::size_t, std::size_t>> basis_row(
    const std::array<std::array<double, N>, N>& rows) {
  std::optional<std::pair<std::size_t, std::size_t>> out;
  for (std::size_t i = 0; i < N; ++i) {
    if (rows[i][N - 1] == 1.0) continue;
    if (out || rows[i][N - 1] != 0.0) return std::nullopt;
    std::size_t ones = 0, k = 0;
    for (std::size_t j = 0; j + 1 < N; ++j) {
      if (rows[i][j] == 1.0) {
        ++ones;
        k = j;
      } else if (rows[i][j] != 0.0) {
        return std::nullopt;
      }
    }
    if (ones != 1) return std::nullopt;
    out = std::pair{i, k};
  }
  return out;
}

// `rows` without row i and column k.
template <std::size_t N>
std::array<std::array<double, N - 1>, N - 1> minor_rows(const std::array<std::array<double, N>, N>& rows,
                                                        std::size_t i, std::size_t k) {
  std::array<std::array<double, N - 1>, N - 1> m;
  for (std::size_t r = 0, mr = 0; r < N; ++r) {
    if (r == i) continue;
    for (std::size_t c = 0, mc = 0; c < N; ++c)
      if (c != k) m[mr][mc++] = rows[r][c];
    ++mr;
  }
  return m;
}

}  // namespace detail

// Kernels that declare `determinant_filter` (Filtered) try the column filter
// first; its answers are certain, so the kernel's own stages only see what
// it leaves. A determinant with one row a basis vector e_k and the others
// affine points (a face's off-plane point against points of the face) is
// (-1)^(i+k) times its minor without that row i and column k, whose rows
// are again affine points: the same sign from a smaller determinant that
// the column filter can take, and whose exact zeros (the faces parallel to
// e_k) are cheap to prove, instead of the full one in the kernel's stages.
// A NaN or an infinity has no sign to certify: the interval filter would
// pass it on and the exact stage cannot represent it, so it is refused
// here, before either (a handful of compares, against tens of ns a sign).
template <std::size_t N>
void require_finite(const std::array<std::array<double, N>, N>& rows) {
  for (const auto& r : rows)
    for (double x : r)
      if (!std::isfinite(x))
        throw Error("point.finite", "a point of the determinant has a NaN or infinite coordinate");
}

template <class K, std::size_t N>
Sign orientation(const std::array<std::array<double, N>, N>& rows) {
  require_finite<N>(rows);
  if constexpr (N >= 3) {
    if (const auto b = detail::basis_row<N>(rows)) {
      const Sign s = orientation<K, N - 1>(detail::minor_rows<N>(rows, b->first, b->second));
      return (b->first + b->second) % 2 == 0 ? s : -s;
    }
  }
  if constexpr (requires { K::determinant_filter; } && N >= 2) {
    if (detail::all_affine<N>(rows)) {
      const Sign s = detail::column_filter<N>(rows);
      if (s != Sign::Zero) return s;
    }
  }
  return K::sign([&rows](auto tag) {
    using T = typename decltype(tag)::type;
    return determinant<T, N>(rows);
  });
}

}  // namespace nvis
