#pragma once
// Planes that support the shaft of a (light, receiver) pair, conv(light u
// receiver), which holds every segment from the light to the receiver: a
// face on the closed far side of one of them meets the shaft only on its
// boundary, so it blocks a set of measure zero and needs no place in the
// pair's BSP. The visibility layer culls such a face too (blocker.hpp, the
// facets of the same hull, exactly); deciding it here first, with CGAL's
// exact orientation on the input doubles, saves building a Face and a
// Blocker for each of the hundreds of faces the bounding-box query returns.
//
// Every facet of the hull holds the light, the receiver, or an edge of one
// polygon and a vertex of the other (a facet meets each polygon in a face of
// it, and two single vertices span no facet), so the supporting planes
// through the polygons and through edge-vertex pairs include all facets.
#include <array>
#include <vector>

#include "shadows/scene/polygon.hpp"

namespace nvis::shadows {

class ShaftPlanes {
 public:
  ShaftPlanes(const scene::Polygon& light, const scene::Polygon& receiver);
  // Is `face` on the closed far side of one of the planes?
  bool separates(const scene::Polygon& face) const;
  std::size_t size() const { return planes_.size(); }

 private:
  using Point = scene::detail::Epick::Point_3;
  struct Plane {
    std::array<Point, 3> p;
    CGAL::Orientation inside;  // the side the shaft's points are on
  };
  void consider(const Point& a, const Point& b, const Point& c);

  std::vector<Point> points_;
  std::vector<Plane> planes_;
};

}  // namespace nvis::shadows
