#pragma once
// Area-preserving map of the unit square onto a convex light polygon, so
// stratified points of the square are stratified on the light: the first
// coordinate picks a fan triangle by area and is rescaled, then the square
// root warp maps onto that triangle.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "shadows/scene/polygon.hpp"
#include "shadows/scene/vec3.hpp"

namespace nvis::shadows {

class LightSampler {
 public:
  explicit LightSampler(const scene::Polygon& p) : p_(p) {
    double total = 0;
    for (std::size_t i = 1; i + 1 < p.size(); ++i) {
      total += 0.5 * scene::norm(scene::cross(p[i] - p[0], p[i + 1] - p[0]));
      cdf_.push_back(total);
    }
    area_ = total;
    for (auto& c : cdf_) c /= total;
    normal_ = scene::normalize(scene::newell_normal(p));
  }
  double area() const { return area_; }
  const scene::Vec3& normal() const { return normal_; }

  scene::Vec3 point(double u, double v) const {
    std::size_t t = 0;
    while (t + 1 < cdf_.size() && u > cdf_[t]) ++t;
    const double lo = t ? cdf_[t - 1] : 0.0;
    const double w = cdf_[t] > lo ? (u - lo) / (cdf_[t] - lo) : 0.0;
    const double s = std::sqrt(std::clamp(w, 0.0, 1.0));
    const auto& a = p_[0];
    const auto& b = p_[t + 1];
    const auto& c = p_[t + 2];
    return (1 - s) * a + (s * (1 - v)) * b + (s * v) * c;
  }

 private:
  scene::Polygon p_;
  std::vector<double> cdf_;
  double area_ = 0;
  scene::Vec3 normal_{};
};

// PCG32 (O'Neill): small, fast, and seeded per pixel, so an image does not
// depend on the thread schedule.
class Pcg32 {
 public:
  Pcg32(std::uint64_t seed, std::uint64_t stream) : inc_((stream << 1u) | 1u) {
    next();
    state_ += seed;
    next();
  }
  std::uint32_t next() {
    const std::uint64_t old = state_;
    state_ = old * 6364136223846793005ull + inc_;
    const auto xorshifted = std::uint32_t(((old >> 18u) ^ old) >> 27u);
    const auto rot = std::uint32_t(old >> 59u);
    return (xorshifted >> rot) | (xorshifted << ((-rot) & 31));
  }
  // Uniform in [0, 1).
  double uniform() { return next() * (1.0 / 4294967296.0); }

 private:
  std::uint64_t state_ = 0, inc_;
};

}  // namespace nvis::shadows
