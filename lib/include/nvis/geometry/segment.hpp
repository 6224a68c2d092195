#pragma once
// A segment of n-space by its two end points: a witness of `visible`
// (PROTOCOL.md), the line through a and b between the faces.
#include <cstddef>

#include "nvis/geometry/point.hpp"

namespace nvis {

template <std::size_t n>
struct Segment {
  Point<n> a, b;
};

}  // namespace nvis
