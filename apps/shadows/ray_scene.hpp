#pragma once
// The scene's faces in Embree (fan triangles, one geometry), for primary
// rays and shadow rays. Embree traces in single precision; the hit point is
// recomputed in double on the face's plane.
#include <embree3/rtcore.h>

#include <cstdint>
#include <vector>

#include "shadows/scene/scene.hpp"

namespace nvis::shadows {

struct SurfaceHit {
  std::int32_t face = -1;  // index into scene.faces, -1 for a miss
  scene::Vec3 x{};         // the point on the face's plane
  scene::Vec3 n{};         // unit face normal, facing the ray's origin
};

class RayScene {
 public:
  explicit RayScene(const scene::Scene& scene);
  ~RayScene();
  RayScene(const RayScene&) = delete;
  RayScene& operator=(const RayScene&) = delete;

  SurfaceHit intersect(const scene::Vec3& origin, const scene::Vec3& direction) const;
  // Is anything hit on the segment from a to b, less its first offset()
  // (a point on a crease lies on the neighbouring face) and its last 1e-4
  // (geometry the light rests on)? Lift a off its face by offset() first.
  bool occluded(const scene::Vec3& a, const scene::Vec3& b) const;
  // The same for up to 8 segments from one origin, as one Embree packet
  // (shadow rays of one pixel are coherent): blocked[i] for targets[i].
  static constexpr int kPacket = 8;
  void occluded_packet(const scene::Vec3& a, const scene::Vec3* targets, int count, bool* blocked) const;
  // A length a little above single-precision noise at the scene's scale,
  // used to lift shadow-ray origins off their face.
  double offset() const { return offset_; }

 private:
  const scene::Scene& scene_;
  RTCDevice device_ = nullptr;
  RTCScene rtc_ = nullptr;
  std::vector<std::int32_t> triangle_face_;  // Embree primID -> face
  std::vector<scene::Vec3> face_normal_;     // unit, from the face's winding
  double offset_ = 0;
};

}  // namespace nvis::shadows
