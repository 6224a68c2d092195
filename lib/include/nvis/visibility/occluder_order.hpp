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

// The side of H_F that p lies on.
template <std::size_t n>
Sign plane_side(const Face<n>& f, const Point<n>& p) {
  std::array<HPoint<n>, n + 1> rows;
  for (std::size_t i = 0; i < n; ++i) rows[i] = f.span[i];
  rows[n] = homogeneous<n>(p);
  return orientation<Double, n + 1>(rows);
}

// Does the open segment (p, q) cross the relative interior of f?
template <std::size_t n>
bool segment_hits(const Point<n>& p, const Point<n>& q, const Face<n>& f) {
  const int sp = to_int(plane_side<n>(f, p)), sq = to_int(plane_side<n>(f, q));
  return sp * sq < 0 && stabs<Double, n>(p, q, f) == Stab::Interior;
}

}  // namespace detail

// Indices of `occluders`, those stabbed by the most sample segments from A
// to B first (ties keep the input order).
template <std::size_t n>
std::vector<std::uint32_t> occluder_order(const std::vector<Point<n>>& a, const std::vector<Point<n>>& b,
                                          const std::vector<Face<n>>& occluders) {
  const auto pa = detail::sample_points<n>(a), pb = detail::sample_points<n>(b);
  std::vector<std::size_t> score(occluders.size(), 0);
  for (std::size_t o = 0; o < occluders.size(); ++o)
    for (const auto& p : pa)
      for (const auto& q : pb)
        if (p != q && detail::segment_hits<n>(p, q, occluders[o])) ++score[o];
  std::vector<std::uint32_t> order(occluders.size());
  std::iota(order.begin(), order.end(), 0u);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::uint32_t x, std::uint32_t y) { return score[x] > score[y]; });
  return order;
}

}  // namespace nvis
