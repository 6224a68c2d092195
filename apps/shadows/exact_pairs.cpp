#include "shadows/exact_pairs.hpp"

#include "shadows/scene/polygon.hpp"
#include "shadows/shaft_planes.hpp"

namespace nvis::shadows {

bool shaft_nonempty(const scene::AreaLight& light, const scene::Polygon& receiver) {
  const scene::Polygon& l = light.vertices;
  const std::size_t c = scene::detail::non_collinear_corner(l);
  const auto a = scene::detail::cgal_point(l[c]), b = scene::detail::cgal_point(l[(c + 1) % l.size()]),
             d = scene::detail::cgal_point(l[(c + 2) % l.size()]);
  // The corner turns the way the whole convex light winds, so POSITIVE is
  // the side its right-hand normal points to: the emitting side.
  for (const auto& v : receiver) {
    const auto o = CGAL::orientation(a, b, d, scene::detail::cgal_point(v));
    if (o == CGAL::POSITIVE || (light.two_sided && o != CGAL::COPLANAR)) return true;
  }
  return false;
}

Points3 points_of(const scene::Polygon& p) {
  Points3 out;
  for (const auto& v : p) out.push_back(v.array());
  return out;
}

std::vector<Points3> candidate_occluders(const scene::Scene& s, const OccluderIndex& index, std::size_t light,
                                         std::size_t receiver) {
  Box box = Box::of(s.lights[light].vertices);
  box.extend(Box::of(s.faces[receiver].vertices));
  std::vector<std::uint32_t> ids;
  index.query(box, ids);
  const ShaftPlanes shaft(s.lights[light].vertices, s.faces[receiver].vertices);
  std::vector<Points3> out;
  for (const std::uint32_t i : ids)
    if (i != receiver && !shaft.separates(s.faces[i].vertices)) out.push_back(points_of(s.faces[i].vertices));
  return out;
}

}  // namespace nvis::shadows
