#pragma once
// Pinhole camera rays through pixel centres (one per pixel, no anti-
// aliasing, as in the seed paper's comparison: images differ only in their
// shading, never in what a pixel sees).
#include <cmath>
#include <numbers>

#include "shadows/scene/scene.hpp"

namespace nvis::shadows {

class CameraRays {
 public:
  explicit CameraRays(const scene::Camera& c) : c_(c) {
    w_ = scene::normalize(c.eye - c.target);
    u_ = scene::normalize(scene::cross(c.up, w_));
    v_ = scene::cross(w_, u_);
    ty_ = std::tan(0.5 * c.fov * std::numbers::pi / 180.0);
    tx_ = ty_ * double(c.width) / double(c.height);
  }
  const scene::Vec3& origin() const { return c_.eye; }
  scene::Vec3 direction(int px, int py) const {
    const double sx = (2.0 * (px + 0.5) / c_.width - 1.0) * tx_;
    const double sy = (1.0 - 2.0 * (py + 0.5) / c_.height) * ty_;
    return scene::normalize(sx * u_ + sy * v_ - w_);
  }

 private:
  scene::Camera c_;
  scene::Vec3 u_{}, v_{}, w_{};
  double tx_ = 0, ty_ = 0;
};

}  // namespace nvis::shadows
