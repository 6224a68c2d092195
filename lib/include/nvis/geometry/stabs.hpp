#pragma once
// Theorem 3: does a line stab a convex (n-1)-face?
#include <cstddef>
#include <string_view>

#include "nvis/geometry/face.hpp"
#include "nvis/geometry/flat.hpp"
#include "nvis/kernels/error.hpp"

namespace nvis {

enum class Stab { Interior, Boundary, Miss, InPlane };

constexpr std::string_view to_string(Stab s) {
  switch (s) {
    case Stab::Interior: return "interior";
    case Stab::Boundary: return "boundary";
    case Stab::Miss: return "miss";
    case Stab::InPlane: return "in_plane";
  }
  return "?";
}

template <class K, std::size_t n>
bool in_hyperplane(const Face<n>& f, const HPoint<n>& p) {
  std::array<HPoint<n>, n + 1> rows;
  for (std::size_t i = 0; i < n; ++i) rows[i] = f.span[i];
  rows[n] = p;
  return orientation<K, n + 1>(rows) == Sign::Zero;
}

// The infinite line through p != q against the face: all signs against the
// oriented boundary flats strictly one way: interior; weakly one way: the
// boundary; both ways: a miss (parallel lines included: their point on H_F
// is at infinity and satisfies no bounded face's inequalities).
template <class K, std::size_t n>
Stab stabs(const Point<n>& p, const Point<n>& q, const Face<n>& f) {
  if (!is_finite<n>(p) || !is_finite<n>(q))
    throw Error("point.finite", "a point of the line has a NaN or infinite coordinate");
  if (p == q) throw Error("line.distinct_points", "a line needs two distinct points");
  const HPoint<n> hp = homogeneous<n>(p), hq = homogeneous<n>(q);
  if (in_hyperplane<K, n>(f, hp) && in_hyperplane<K, n>(f, hq)) return Stab::InPlane;
  bool pos = false, neg = false, zero = false;
  for (const auto& b : f.boundary) {
    const Sign s = side<K, n>(hp, hq, b);
    pos = pos || s == Sign::Positive;
    neg = neg || s == Sign::Negative;
    zero = zero || s == Sign::Zero;
    if (pos && neg) return Stab::Miss;
  }
  return zero ? Stab::Boundary : Stab::Interior;
}

}  // namespace nvis
