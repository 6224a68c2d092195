#pragma once
// Hidden polygon-to-polygon scenes in 3-space, the kind a city gives
// (Haumont, Makinen and Nirenstein, EGSR 2005): A and B the unit squares in
// z = 0 and z = 1, and between them walls made of many triangles, whose
// answers are known by construction. A line from A to B moves at most 1 in
// x and in y per unit of z, so over a depth gap d it moves at most d
// sideways in each axis; that settles which of these walls close the shaft.
// Every wall spans [-0.25, 1.25]^2, beyond the shaft's cross-section at
// every depth in between.
#include <cstdint>
#include <vector>

#include "nvis/geometry/point.hpp"
#include "nvis/testing/inputs.hpp"

namespace nvis::gen {

using Triangle = std::vector<Point<3>>;

inline std::vector<Point<3>> unit_square(double z) {
  return {{0, 0, z}, {1, 0, z}, {1, 1, z}, {0, 1, z}};
}

// The rectangle [x0, x1] x [y0, y1] at height z as two triangles sharing its
// diagonal.
inline void add_quad(std::vector<Triangle>& out, double x0, double y0, double x1, double y1, double z) {
  out.push_back({{x0, y0, z}, {x1, y0, z}, {x1, y1, z}});
  out.push_back({{x0, y0, z}, {x1, y1, z}, {x0, y1, z}});
}

// A g x g grid of tiles in z = 0.5, neighbours sharing edges and corners:
// hidden (the tiles cover the plane's cross-section, and a line crossing
// it off the tiles' edges meets a tile's interior).
inline std::vector<Triangle> tiled_wall(int g) {
  std::vector<Triangle> out;
  const double w = 1.5 / g;
  for (int i = 0; i < g; ++i)
    for (int j = 0; j < g; ++j)
      add_quad(out, -0.25 + i * w, -0.25 + j * w, -0.25 + (i + 1) * w, -0.25 + (j + 1) * w, 0.5);
  return out;
}

// The tiles at random heights in [0.4, 0.6], each grown by `overlap` on
// every side. Neighbours differ in height by at most 0.2, so a line
// between them moves at most 0.2 sideways, and an overlap above 0.1 leaves
// no gap: hidden. Smaller overlaps may leave gaps.
inline std::vector<Triangle> staggered_wall(int g, double overlap, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<Triangle> out;
  const double w = 1.5 / g, e = overlap;
  for (int i = 0; i < g; ++i)
    for (int j = 0; j < g; ++j) {
      const double x0 = -0.25 + i * w, y0 = -0.25 + j * w, z = uniform(rng, 0.4, 0.6);
      add_quad(out, x0 - e, y0 - e, x0 + w + e, y0 + w + e, z);
    }
  return out;
}

// A wall in z = 0.4 with a square window in each of its g x g tiles (the
// tile's middle third), and behind each window, in z = 0.6, a plate reaching
// `margin` beyond it on every side. A line through a window moves at most 0.2
// sideways before z = 0.6, so margins of 0.2 or more close the shaft (hidden;
// with margins of w/3 or more the plates also cover their layer by themselves,
// touching or overlapping one another). With a margin of w/6 (w = 1.5/g the
// tile's width), lines through a window's edge with a slope above 1.25/g miss
// its plate: for g >= 3 some window inside the shaft admits such lines
// (partial); for g = 2 the windows lie too near the shaft's sides for lines
// that steep (hidden).
inline std::vector<Triangle> windowed_wall(int g, double margin) {
  std::vector<Triangle> out;
  const double w = 1.5 / g, a = w / 3;
  for (int i = 0; i < g; ++i)
    for (int j = 0; j < g; ++j) {
      const double x0 = -0.25 + i * w, y0 = -0.25 + j * w, x1 = x0 + w, y1 = y0 + w;
      add_quad(out, x0, y0, x1, y0 + a, 0.4);
      add_quad(out, x0, y1 - a, x1, y1, 0.4);
      add_quad(out, x0, y0 + a, x0 + a, y1 - a, 0.4);
      add_quad(out, x1 - a, y0 + a, x1, y1 - a, 0.4);
      add_quad(out, x0 + a - margin, y0 + a - margin, x1 - a + margin, y1 - a + margin, 0.6);
    }
  return out;
}

}  // namespace nvis::gen
