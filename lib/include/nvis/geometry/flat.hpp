#pragma once
// An oriented (n-2)-flat of the n-space, given by n-1 homogeneous points and
// an orientation sign (+1 or -1; for n = 2 a flat is one point, whose
// orientation cannot be changed by reordering). side(line, flat) is the sign
// of L ^ F (Property 2), i.e. of the hyperplane dual to F in the line space
// evaluated at L (Theorem 2).
#include <array>
#include <cstddef>

#include "nvis/geometry/orientation.hpp"
#include "nvis/geometry/point.hpp"

namespace nvis {

template <std::size_t n>
struct Flat {
  std::array<HPoint<n>, n - 1> points;
  int orientation = 1;
};

// The sign of (p ^ q) ^ F.
template <class K, std::size_t n>
Sign side(const HPoint<n>& p, const HPoint<n>& q, const Flat<n>& f) {
  std::array<HPoint<n>, n + 1> rows;
  rows[0] = p;
  rows[1] = q;
  for (std::size_t i = 0; i + 1 < n; ++i) rows[i + 2] = f.points[i];
  const Sign s = orientation<K, n + 1>(rows);
  return f.orientation < 0 ? -s : s;
}

// Do the flats through the affine points f and through g coincide? Iff
// every point of g lies on f's flat, i.e. with f's n - 1 points makes n
// affinely dependent points: then every maximal minor of their differences
// vanishes, and the minor without coordinate c is the orientation of the
// points with coordinate c dropped, n affine points of the (n-1)-space.
// Cheaper than comparing the flats' line-space hyperplanes, whose exact
// values a filtered kernel must compute to see that they are parallel.
template <class K, std::size_t n>
bool same_flat(const std::array<HPoint<n>, n - 1>& f, const std::array<HPoint<n>, n - 1>& g) {
  for (const auto& q : g)
    for (std::size_t c = 0; c < n; ++c) {
      std::array<std::array<double, n>, n> rows;
      for (std::size_t i = 0; i < n; ++i) {
        const HPoint<n>& p = i + 1 < n ? f[i] : q;
        for (std::size_t j = 0, k = 0; j <= n; ++j)
          if (j != c) rows[i][k++] = p[j];
      }
      if (orientation<K, n>(rows) != Sign::Zero) return false;
    }
  return true;
}

// Are all the points affine (last coordinate 1), as same_flat needs?
template <std::size_t n>
bool affine_points(const std::array<HPoint<n>, n - 1>& f) {
  for (const auto& p : f)
    if (p[n] != 1.0) return false;
  return true;
}

}  // namespace nvis
