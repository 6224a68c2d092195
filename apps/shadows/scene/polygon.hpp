#pragma once
// Exact shape predicates for scene polygons. The visibility layer needs every
// face to lie exactly in its plane and to be convex (geometry/face.hpp), so
// planarity, collinearity and convexity are decided with CGAL's exact
// predicates on the input doubles, never with a tolerance.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <cstddef>
#include <vector>

#include "shadows/scene/vec3.hpp"

namespace nvis::scene {

using Polygon = std::vector<Vec3>;

namespace detail {

using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;
inline Epick::Point_3 cgal_point(const Vec3& p) {
  return {p[0], p[1], p[2]};
}

inline bool collinear(const Vec3& a, const Vec3& b, const Vec3& c) {
  return CGAL::collinear(cgal_point(a), cgal_point(b), cgal_point(c));
}

// An index i such that vertices i, i+1, i+2 are not collinear, or size().
inline std::size_t non_collinear_corner(const Polygon& p) {
  for (std::size_t i = 0; i < p.size(); ++i)
    if (!collinear(p[i], p[(i + 1) % p.size()], p[(i + 2) % p.size()])) return i;
  return p.size();
}

}  // namespace detail

// Drops repeated vertices (consecutive or closing) so no edge has length 0.
inline Polygon without_repeats(const Polygon& p) {
  Polygon out;
  for (const auto& v : p)
    if (out.empty() || out.back() != v) out.push_back(v);
  while (out.size() > 1 && out.front() == out.back()) out.pop_back();
  return out;
}

// Drops vertices that lie on the line of their neighbours (straight angles
// and spikes): they add no area and would make an edge's flat degenerate.
inline Polygon without_collinear(Polygon p) {
  bool changed = true;
  while (changed && p.size() >= 3) {
    changed = false;
    for (std::size_t i = 0; i < p.size() && p.size() >= 3; ++i) {
      const std::size_t k = p.size();
      if (detail::collinear(p[(i + k - 1) % k], p[i], p[(i + 1) % k])) {
        p.erase(p.begin() + static_cast<std::ptrdiff_t>(i));
        changed = true;
      }
    }
  }
  return p;
}

// Every vertex exactly in the plane of one non-collinear corner.
inline bool is_planar(const Polygon& p) {
  const std::size_t c = detail::non_collinear_corner(p);
  if (c == p.size()) return false;
  const auto a = detail::cgal_point(p[c]), b = detail::cgal_point(p[(c + 1) % p.size()]),
             d = detail::cgal_point(p[(c + 2) % p.size()]);
  for (const auto& v : p)
    if (CGAL::orientation(a, b, d, detail::cgal_point(v)) != CGAL::COPLANAR) return false;
  return true;
}

// For a planar polygon without collinear vertices: is it strictly convex,
// i.e. does every edge's line leave all other vertices strictly on the side
// of the vertex after the edge? That holds iff the vertices are in convex
// position and listed in boundary order.
inline bool is_strictly_convex(const Polygon& p) {
  const std::size_t k = p.size();
  if (k < 3) return false;
  for (std::size_t i = 0; i < k; ++i) {
    const auto a = detail::cgal_point(p[i]), b = detail::cgal_point(p[(i + 1) % k]),
               c = detail::cgal_point(p[(i + 2) % k]);
    if (CGAL::collinear(a, b, c)) return false;
    for (std::size_t j = 0; j < k; ++j) {
      if (j == i || j == (i + 1) % k) continue;
      if (CGAL::coplanar_orientation(a, b, c, detail::cgal_point(p[j])) != CGAL::POSITIVE) return false;
    }
  }
  return true;
}

// Newell's normal: (twice the) vector area, well defined for any polygon.
inline Vec3 newell_normal(const Polygon& p) {
  Vec3 n{0, 0, 0};
  for (std::size_t i = 0; i < p.size(); ++i) n = n + cross(p[i], p[(i + 1) % p.size()]);
  return n;
}

inline double area(const Polygon& p) {
  // Relative to the first vertex, so far-away polygons keep their digits.
  Vec3 n{0, 0, 0};
  for (std::size_t i = 1; i + 1 < p.size(); ++i) n = n + cross(p[i] - p[0], p[i + 1] - p[0]);
  return 0.5 * norm(n);
}

}  // namespace nvis::scene
