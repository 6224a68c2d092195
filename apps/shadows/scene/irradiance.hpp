#pragma once
// Irradiance from a uniform Lambertian polygon, by Lambert's formula: at a
// point x with unit normal n, a polygon v_0..v_{k-1} lying in x's upper
// half-space {y : n.(y - x) >= 0} subtends the projected solid angle
//   Phi = 1/2 |sum_i theta_i n.g_i|,
// theta_i the angle v_i x v_{i+1}, g_i the unit normal of the plane through
// x, v_i and v_{i+1}; the irradiance is E = L Phi for radiance L. This is
// what the exact method applies to each visible light piece.
//
// A polygon reaching below x's horizon is first clipped to the upper half-
// space (Sutherland-Hodgman against one plane). The clip points are
// rounded doubles, but the integrand cos(theta_x) vanishes on the horizon,
// so an O(eps) move of a cut point changes Phi by O(eps^2) of the piece's
// size: far below the formula's own O(eps) rounding.
#include <cmath>
#include <cstddef>

#include "shadows/scene/polygon.hpp"
#include "shadows/scene/vec3.hpp"

namespace nvis::scene {

inline Polygon clip_to_upper_halfspace(const Polygon& p, const Vec3& x, const Vec3& n) {
  Polygon out;
  const std::size_t k = p.size();
  for (std::size_t i = 0; i < k; ++i) {
    const Vec3& a = p[i];
    const Vec3& b = p[(i + 1) % k];
    const double da = dot(n, a - x), db = dot(n, b - x);
    if (da >= 0) out.push_back(a);
    if ((da > 0 && db < 0) || (da < 0 && db > 0)) out.push_back(a + (da / (da - db)) * (b - a));
  }
  return out;
}

// Phi for a polygon already in the upper half-space, of either winding.
inline double projected_solid_angle_unclipped(const Vec3& x, const Vec3& n, const Polygon& p) {
  double sum = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec3 a = p[i] - x, b = p[(i + 1) % p.size()] - x;
    const Vec3 c = cross(a, b);
    const double s = norm(c);
    if (s == 0) continue;  // an edge pointing at x adds no area
    sum += std::atan2(s, dot(a, b)) * dot(n, c) / s;
  }
  return 0.5 * std::abs(sum);
}

inline double projected_solid_angle(const Vec3& x, const Vec3& n, const Polygon& p) {
  const Polygon q = clip_to_upper_halfspace(p, x, n);
  return q.size() < 3 ? 0.0 : projected_solid_angle_unclipped(x, n, q);
}

// The same for a polygon of library points (std::array<double, 3>), as the
// exact method's pieces come: clipped only when it reaches below x's
// horizon, which a light wholly above the receiver's plane never does.
template <class Points>
double projected_solid_angle_of(const Vec3& x, const Vec3& n, const Points& p) {
  thread_local Polygon q;
  q.clear();
  bool above = true;
  for (const auto& v : p) {
    q.push_back({v[0], v[1], v[2]});
    above = above && dot(n, q.back() - x) >= 0;
  }
  return above ? projected_solid_angle_unclipped(x, n, q) : projected_solid_angle(x, n, q);
}

// E = L Phi per channel; n must be a unit vector.
inline Vec3 irradiance(const Vec3& x, const Vec3& n, const Polygon& p, const Vec3& radiance) {
  return projected_solid_angle(x, n, p) * radiance;
}

inline double irradiance(const Vec3& x, const Vec3& n, const Polygon& p, double radiance) {
  return projected_solid_angle(x, n, p) * radiance;
}

}  // namespace nvis::scene
