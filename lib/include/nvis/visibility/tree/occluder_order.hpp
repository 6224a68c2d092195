#pragma once
// The order in which the builder inserts occluders (builder.hpp). Any order
// gives the same visible set P_AB - U P_ABOi (set union commutes), but not
// the same tree: an occluder that closes much of the shaft early turns cells
// into occluded leaves, which later occluders never split, so inserting the
// big blockers first keeps the tree small. How much an occluder blocks is
// estimated by the sample segments between a few points of A and of B that
// cross it, tested in plain doubles: the estimate only ranks occluders and
// decides nothing about visibility, so rounding can cost nodes, never
// exactness.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <numeric>
#include <vector>

#include "nvis/geometry/stabs.hpp"
#include "nvis/kernels/kernels.hpp"

namespace nvis {

namespace detail {

// The centroid of the face and the midpoints between it and each vertex:
// points well inside the face that spread over it.
template <std::size_t n>
std::vector<Point<n>> sample_points(const std::vector<Point<n>>& vertices) {
  Point<n> c{};
  for (const auto& v : vertices)
    for (std::size_t k = 0; k < n; ++k) c[k] += v[k] / double(vertices.size());
  std::vector<Point<n>> out{c};
  for (const auto& v : vertices) {
    Point<n> m;
    for (std::size_t k = 0; k < n; ++k) m[k] = 0.5 * (v[k] + c[k]);
    out.push_back(m);
  }
  return out;
}

// det(span of H_F, p) in doubles: affine in p, and its sign is the side of
// H_F that p lies on (orientation<Double>'s).
template <std::size_t n>
double plane_value(const Face<n>& f, const Point<n>& p) {
  std::array<HPoint<n>, n + 1> rows;
  for (std::size_t i = 0; i < n; ++i) rows[i] = f.span[i];
  rows[n] = homogeneous<n>(p);
  return determinant<double, n + 1>(rows);
}

// The face's bounding box, grown by a margin far above the rounding of
// crosses_in(): a segment whose crossing with H_F lies outside it misses
// the face, and stabs() is not asked.
template <std::size_t n>
std::array<Point<n>, 2> loose_box(const std::vector<Point<n>>& vertices) {
  std::array<Point<n>, 2> box{vertices[0], vertices[0]};
  for (const auto& v : vertices)
    for (std::size_t k = 0; k < n; ++k) {
      box[0][k] = std::fmin(box[0][k], v[k]);
      box[1][k] = std::fmax(box[1][k], v[k]);
    }
  for (std::size_t k = 0; k < n; ++k) {
    const double m = 1e-6 * (box[1][k] - box[0][k]) + 1e-9 * std::fmax(1.0, std::fmax(-box[0][k], box[1][k]));
    box[0][k] -= m;
    box[1][k] += m;
  }
  return box;
}

// Is the point where segment (p, q) crosses H_F, at the plane values vp and
// vq of opposite signs, inside the box? A crossing that overflows is taken
// as inside, so that stabs() decides it, as it did for every segment.
template <std::size_t n>
bool crosses_in(const std::array<Point<n>, 2>& box, const Point<n>& p, const Point<n>& q, double vp,
                double vq) {
  const double t = vp / (vp - vq);
  for (std::size_t k = 0; k < n; ++k) {
    const double x = p[k] + t * (q[k] - p[k]);
    if (std::isfinite(x) && !(x >= box[0][k] && x <= box[1][k])) return false;
  }
  return true;
}

// How many of the segments between the points pa and pb cross the relative
// interior of f. Each point's side of H_F is computed once, and a segment
// crossing H_F outside the face's box costs no stabs().
template <std::size_t n>
std::size_t crossings(const std::vector<Point<n>>& pa, const std::vector<Point<n>>& pb, const Face<n>& f) {
  const auto box = loose_box<n>(f.vertices);
  std::vector<double> va, vb;
  for (const auto& p : pa) va.push_back(plane_value<n>(f, p));
  for (const auto& q : pb) vb.push_back(plane_value<n>(f, q));
  std::size_t out = 0;
  for (std::size_t i = 0; i < pa.size(); ++i)
    for (std::size_t j = 0; j < pb.size(); ++j) {
      const int si = to_int(sign_of(va[i])), sj = to_int(sign_of(vb[j]));
      if (pa[i] == pb[j] || si * sj >= 0 || !crosses_in<n>(box, pa[i], pb[j], va[i], vb[j])) continue;
      out += stabs<Double, n>(pa[i], pb[j], f) == Stab::Interior;
    }
  return out;
}

}  // namespace detail

// Indices of `occluders`, those stabbed by the most sample segments from A
// to B first (ties keep the input order).
template <std::size_t n>
std::vector<std::uint32_t> occluder_order(const std::vector<Point<n>>& a, const std::vector<Point<n>>& b,
                                          const std::vector<Face<n>>& occluders) {
  const auto pa = detail::sample_points<n>(a), pb = detail::sample_points<n>(b);
  std::vector<std::size_t> score(occluders.size(), 0);
  for (std::size_t o = 0; o < occluders.size(); ++o) score[o] = detail::crossings<n>(pa, pb, occluders[o]);
  std::vector<std::uint32_t> order(occluders.size());
  std::iota(order.begin(), order.end(), 0u);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::uint32_t x, std::uint32_t y) { return score[x] > score[y]; });
  return order;
}

// Indices of `occluders`, the nearest to A first: their centroids' distance
// to A's centroid, in doubles (ties keep the input order). From an area
// light, this is the order in which its lines meet the occluders, so the
// occluders it hides behind nearer ones meet cells already occluded and
// split nothing: on a scanned mesh over a ground, half the build time of
// the biggest-blockers order and a fifth of its nodes (docs/shadows.md).
template <std::size_t n>
std::vector<std::uint32_t> nearest_order(const std::vector<Point<n>>& a,
                                         const std::vector<Face<n>>& occluders) {
  const Point<n> c = detail::sample_points<n>(a)[0];
  std::vector<double> d(occluders.size(), 0);
  for (std::size_t o = 0; o < occluders.size(); ++o) {
    const Point<n> m = detail::sample_points<n>(occluders[o].vertices)[0];
    for (std::size_t k = 0; k < n; ++k) d[o] += (m[k] - c[k]) * (m[k] - c[k]);
  }
  std::vector<std::uint32_t> order(occluders.size());
  std::iota(order.begin(), order.end(), 0u);
  std::stable_sort(order.begin(), order.end(), [&](std::uint32_t x, std::uint32_t y) { return d[x] < d[y]; });
  return order;
}

}  // namespace nvis
