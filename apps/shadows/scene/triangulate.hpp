#pragma once
// Splits a polygon that is not a convex planar face into triangles, which
// are always planar: ear clipping in the coordinate plane most parallel to
// the polygon (its Newell normal). Only the split's topology comes from
// floating point; the triangles' corners are the input vertices unchanged.
// Self-intersecting input has no ears left at some point; the rest is then
// fanned, which covers the same vertices (garbage in, triangles out).
#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

#include "shadows/scene/polygon.hpp"

namespace nvis::scene {

namespace detail {

struct Projected {
  double x, y;
};

inline std::vector<Projected> project(const Polygon& p) {
  const Vec3 n = newell_normal(p);
  std::size_t drop = 0;
  for (std::size_t a = 1; a < 3; ++a)
    if (std::abs(n[a]) > std::abs(n[drop])) drop = a;
  const std::size_t u = (drop + 1) % 3, v = (drop + 2) % 3;
  // Keep the projected winding counter-clockwise.
  const double s = n[drop] >= 0 ? 1.0 : -1.0;
  std::vector<Projected> out;
  for (const auto& q : p) out.push_back({q[u], s * q[v]});
  return out;
}

inline double turn(const Projected& a, const Projected& b, const Projected& c) {
  return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

inline bool inside_triangle(const Projected& p, const Projected& a, const Projected& b, const Projected& c) {
  return turn(a, b, p) >= 0 && turn(b, c, p) >= 0 && turn(c, a, p) >= 0;
}

inline bool is_ear(const std::vector<Projected>& q, const std::vector<std::size_t>& ring, std::size_t i) {
  const std::size_t k = ring.size();
  const auto& a = q[ring[(i + k - 1) % k]];
  const auto& b = q[ring[i]];
  const auto& c = q[ring[(i + 1) % k]];
  if (turn(a, b, c) <= 0) return false;
  for (std::size_t j = 0; j < k; ++j) {
    if (j == i || j == (i + 1) % k || j == (i + k - 1) % k) continue;
    if (inside_triangle(q[ring[j]], a, b, c)) return false;
  }
  return true;
}

}  // namespace detail

inline std::vector<Polygon> triangulate(const Polygon& p) {
  std::vector<Polygon> out;
  if (p.size() < 3) return out;
  const auto q = detail::project(p);
  std::vector<std::size_t> ring(p.size());
  for (std::size_t i = 0; i < ring.size(); ++i) ring[i] = i;
  while (ring.size() > 3) {
    std::size_t ear = ring.size();
    for (std::size_t i = 0; i < ring.size() && ear == ring.size(); ++i)
      if (detail::is_ear(q, ring, i)) ear = i;
    if (ear == ring.size()) break;
    const std::size_t k = ring.size();
    out.push_back({p[ring[(ear + k - 1) % k]], p[ring[ear]], p[ring[(ear + 1) % k]]});
    ring.erase(ring.begin() + static_cast<std::ptrdiff_t>(ear));
  }
  for (std::size_t i = 1; i + 1 < ring.size(); ++i) out.push_back({p[ring[0]], p[ring[i]], p[ring[i + 1]]});
  return out;
}

// A convex polygon as a fan of convex pieces of at most `most` vertices
// (most >= 3), each sharing its first edge with the one before: every
// piece's vertices are vertices of the polygon, so each piece is exactly
// as planar and strictly convex as the polygon.
inline std::vector<Polygon> convex_pieces(const Polygon& p, std::size_t most) {
  std::vector<Polygon> out;
  for (std::size_t s = 1; s + 1 < p.size(); s += most - 2) {
    Polygon piece{p[0]};
    for (std::size_t k = s; k < p.size() && k < s + most - 1; ++k) piece.push_back(p[k]);
    out.push_back(std::move(piece));
  }
  return out;
}

}  // namespace nvis::scene
