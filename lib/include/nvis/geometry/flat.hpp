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

}  // namespace nvis
