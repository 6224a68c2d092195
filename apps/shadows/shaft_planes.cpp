#include "shadows/shaft_planes.hpp"

namespace nvis::shadows {

ShaftPlanes::ShaftPlanes(const scene::Polygon& light, const scene::Polygon& receiver) {
  for (const auto& v : light) points_.push_back(scene::detail::cgal_point(v));
  for (const auto& v : receiver) points_.push_back(scene::detail::cgal_point(v));
  const std::size_t nl = light.size(), nr = receiver.size();
  const auto at = [&](std::size_t first, std::size_t size, std::size_t i) -> const Point& {
    return points_[first + i % size];
  };
  const std::size_t cl = scene::detail::non_collinear_corner(light),
                    cr = scene::detail::non_collinear_corner(receiver);
  if (cl < nl) consider(at(0, nl, cl), at(0, nl, cl + 1), at(0, nl, cl + 2));
  if (cr < nr) consider(at(nl, nr, cr), at(nl, nr, cr + 1), at(nl, nr, cr + 2));
  for (std::size_t e = 0; e < nl; ++e)
    for (std::size_t v = 0; v < nr; ++v) consider(at(0, nl, e), at(0, nl, e + 1), at(nl, nr, v));
  for (std::size_t e = 0; e < nr; ++e)
    for (std::size_t v = 0; v < nl; ++v) consider(at(nl, nr, e), at(nl, nr, e + 1), at(0, nl, v));
}

// Keeps the plane abc if it supports the shaft: every point on one closed
// side, some strictly.
void ShaftPlanes::consider(const Point& a, const Point& b, const Point& c) {
  if (CGAL::collinear(a, b, c)) return;
  bool pos = false, neg = false;
  for (const auto& x : points_) {
    const auto o = CGAL::orientation(a, b, c, x);
    pos = pos || o == CGAL::POSITIVE;
    neg = neg || o == CGAL::NEGATIVE;
    if (pos && neg) return;
  }
  if (pos || neg) planes_.push_back({{a, b, c}, pos ? CGAL::POSITIVE : CGAL::NEGATIVE});
}

bool ShaftPlanes::separates(const scene::Polygon& face) const {
  for (const auto& pl : planes_) {
    bool inside = false;
    for (const auto& v : face)
      if ((inside = CGAL::orientation(pl.p[0], pl.p[1], pl.p[2], scene::detail::cgal_point(v)) == pl.inside))
        break;
    if (!inside) return true;
  }
  return false;
}

}  // namespace nvis::shadows
