#pragma once
// A witness line of a cell: two double points, one near A and one near B,
// whose line lies strictly inside the cell, checked exactly. Strictly inside
// a cell of a piece means strictly inside the piece's minimal polytope, so
// the line is real, stabs the relative interiors of A and B (Theorem 4,
// property 2) and, with it, an open set of real lines does: the cell holds
// real lines in a set of positive measure.
//
// Candidates come without square roots. A bivector c of the cell (its
// vertex centroid, and points between it and each vertex) meets H_A in
// meet_point(c, alpha) and H_B in meet_point(c, beta) (line_maps.hpp); for a
// real line c = a ^ b these are -alpha(b) a and beta(a) b, so with the
// piece's side signs the pair is (a, b) again, and for c near the
// Grassmannian the line through the two points stays near c. The points are
// computed and rounded in doubles; only the exact test of the rounded line
// decides, so rounding can never make a witness wrong. When every such
// candidate fails, a certified kernel can try them again computed exactly
// (exact_witness_line, exact_witness.hpp): the doubles can lose the
// coordinates that matter.
#include <array>
#include <cmath>
#include <cstddef>
#include <optional>
#include <utility>
#include <vector>

#include "nvis/geometry/point.hpp"
#include "nvis/geometry/segment.hpp"
#include "nvis/kernels/budget.hpp"
#include "nvis/visibility/shaft/line_maps.hpp"
#include "nvis/visibility/shaft/shaft.hpp"
#include "nvis/visibility/witness/exact_witness.hpp"

namespace nvis {

namespace detail {

template <std::size_t D>
std::array<double, D> unit(std::array<double, D> v) {
  double m = 0;
  for (double x : v) m = std::fmax(m, std::fabs(x));
  if (m > 0)
    for (auto& x : v) x /= m;
  return v;
}

// meet_point in doubles: x_j = sum_i w_i L_ij, L antisymmetric.
template <std::size_t n>
std::array<double, n + 1> meet_point_d(const std::array<double, line_space_dim<n>>& l,
                                       const std::array<double, n + 1>& w) {
  std::array<double, n + 1> x{};
  std::size_t k = 0;
  for (std::size_t i = 0; i <= n; ++i)
    for (std::size_t j = i + 1; j <= n; ++j, ++k) {
      x[j] += w[i] * l[k];
      x[i] -= w[j] * l[k];
    }
  return x;
}

template <std::size_t n>
std::optional<Point<n>> affine(const std::array<double, n + 1>& x) {
  if (!(x[n] != 0)) return std::nullopt;
  Point<n> p;
  for (std::size_t i = 0; i < n; ++i) p[i] = x[i] / x[n];
  if (!is_finite<n>(p)) return std::nullopt;
  return p;
}

// Where the line through p and q meets the hyperplane h, in doubles:
// h(p) q - h(q) p.
template <std::size_t n>
std::optional<Point<n>> meet_in_doubles(const Point<n>& p, const Point<n>& q,
                                        const std::array<double, n + 1>& h) {
  const HPoint<n> hp = homogeneous<n>(p), hq = homogeneous<n>(q);
  double dp = 0, dq = 0;
  for (std::size_t i = 0; i <= n; ++i) {
    dp += h[i] * hp[i];
    dq += h[i] * hq[i];
  }
  std::array<double, n + 1> x;
  for (std::size_t i = 0; i <= n; ++i) x[i] = dp * hq[i] - dq * hp[i];
  return affine<n>(x);
}

template <class K, std::size_t n>
std::vector<std::array<double, line_space_dim<n>>> witness_candidates(const LineCone<K, n>& cell) {
  constexpr std::size_t D = line_space_dim<n>;
  std::vector<std::array<double, D>> v;
  std::array<double, D> c{};
  for (const auto& x : cell.vertices()) {
    v.push_back(unit<D>(rounded<K, D>(x, true)));
    for (std::size_t i = 0; i < D; ++i) c[i] += v.back()[i] / static_cast<double>(cell.num_vertices());
  }
  std::vector<std::array<double, D>> out{c};
  for (double t : {0.5, 0.25, 0.75, 0.9})
    for (const auto& x : v) {
      std::array<double, D> y;
      for (std::size_t i = 0; i < D; ++i) y[i] = (1 - t) * c[i] + t * x[i];
      out.push_back(y);
    }
  return out;
}

// Is the line through a and b (when both exist and differ) strictly inside
// the cell?
template <class K, std::size_t n>
std::optional<Segment<n>> accepted(const LineCone<K, n>& cell, const std::optional<Point<n>>& a,
                                   const std::optional<Point<n>>& b) {
  charge_budget(cell.num_facets());  // budget.hpp: every witness search tests its candidates here
  if (!a || !b || *a == *b) return std::nullopt;
  if (!cell.contains_strictly(line_vec<K, n>(homogeneous<n>(*a), homogeneous<n>(*b)))) return std::nullopt;
  return Segment<n>{*a, *b};
}

// H_A and H_B exactly, oriented as in witness_line.
template <class K, std::size_t n>
std::pair<ExactVector<n + 1>, ExactVector<n + 1>> oriented_planes(const Shaft<K, n>& shaft,
                                                                  const ShaftPiece<K, n>& piece) {
  std::pair<ExactVector<n + 1>, ExactVector<n + 1>> h{K::exact(shaft.ha), K::exact(shaft.hb)};
  if (piece.sigma_a > 0)
    for (auto& x : h.first) x = -x;
  if (piece.sigma_b < 0)
    for (auto& x : h.second) x = -x;
  return h;
}

}  // namespace detail

template <class K, std::size_t n>
std::optional<Segment<n>> witness_line(const LineCone<K, n>& cell, const Shaft<K, n>& shaft,
                                       const ShaftPiece<K, n>& piece) {
  auto ha = rounded<K, n + 1>(shaft.ha, true), hb = rounded<K, n + 1>(shaft.hb, true);
  for (auto& x : ha) x *= -piece.sigma_a;
  for (auto& x : hb) x *= piece.sigma_b;
  for (const auto& c : detail::witness_candidates<K, n>(cell))
    if (auto w = detail::accepted<K, n>(cell, detail::affine<n>(detail::meet_point_d<n>(c, ha)),
                                        detail::affine<n>(detail::meet_point_d<n>(c, hb))))
      return w;
  return std::nullopt;
}

// The same from exactly computed candidates (exact_witness.hpp), for a
// certified kernel once witness_line has failed: dearer (exact vertices,
// exact meets), so it is tried after the cheaper proof that the cell holds
// no real line (visibility.hpp, `reality`).
// H_A and H_B are oriented as in witness_line.
// The frame depends on A and B only: make it once per shaft
// (detail::balance_frame).
template <class K, std::size_t n>
std::optional<Segment<n>> exact_witness_line(const LineCone<K, n>& cell, const Shaft<K, n>& shaft,
                                             const ShaftPiece<K, n>& piece,
                                             const detail::BalanceFrame<n>& frame) {
  static_assert(K::certified);
  const auto [ha, hb] = detail::oriented_planes<K, n>(shaft, piece);
  std::vector<ExactVector<line_space_dim<n>>> vertices;
  for (const auto& x : cell.vertices()) vertices.push_back(K::exact(x));
  for (const auto& c : detail::exact_witness_candidates<n>(vertices, frame))
    if (auto w = detail::accepted<K, n>(cell, detail::nearest_point<n>(meet_point<Exact, n>(c, ha)),
                                        detail::nearest_point<n>(meet_point<Exact, n>(c, hb))))
      return w;
  return std::nullopt;
}

}  // namespace nvis
