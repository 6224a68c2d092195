#pragma once
// The seam between the renderer and a visibility method: for a point x on a
// receiver face, which part of a light does x see? The exact method answers
// from its line-space BSP of the pair (light, receiver) (seed paper, Sect.
// 5.2.1); Unoccluded answers "all of it", which is the ground truth for an
// empty shaft and lets the shading be tested without any visibility.
#include <cstddef>
#include <vector>

#include "shadows/scene/irradiance.hpp"
#include "shadows/scene/scene.hpp"

namespace nvis::scene {

class LightVisibility {
 public:
  virtual ~LightVisibility() = default;
  // Appends to `out` the part of scene.lights[light] visible from x, a point
  // of scene.faces[receiver] on the side the camera sees, as convex polygons
  // in the light's plane with pairwise disjoint interiors (none if x sees
  // nothing of it). Called from many threads at once.
  virtual void visible_parts(std::size_t light, std::size_t receiver, const Vec3& x,
                             std::vector<Polygon>& out) const = 0;
  // Lambert's Phi of that part for the unit normal n (irradiance.hpp): the
  // sum over visible_parts, which a method may compute without them.
  virtual double visible_solid_angle(std::size_t light, std::size_t receiver, const Vec3& x,
                                     const Vec3& n) const {
    thread_local std::vector<Polygon> parts;
    parts.clear();
    visible_parts(light, receiver, x, parts);
    double phi = 0;
    for (const auto& p : parts) phi += projected_solid_angle(x, n, p);
    return phi;
  }
};

class Unoccluded final : public LightVisibility {
 public:
  explicit Unoccluded(const Scene& scene) : scene_(scene) {}
  void visible_parts(std::size_t light, std::size_t, const Vec3&, std::vector<Polygon>& out) const override {
    out.push_back(scene_.lights[light].vertices);
  }

 private:
  const Scene& scene_;
};

}  // namespace nvis::scene
