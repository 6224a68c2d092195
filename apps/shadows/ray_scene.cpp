#include "shadows/ray_scene.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "nvis/kernels/error.hpp"
#include "shadows/scene/polygon.hpp"

namespace nvis::shadows {

using scene::Vec3;

namespace {

void check_device(RTCDevice device, const char* what) {
  const RTCError e = rtcGetDeviceError(device);
  if (e != RTC_ERROR_NONE)
    throw Error("embree",
                std::string("Embree failed to ") + what + " (error " + std::to_string(int(e)) + ")");
}

// The point of the convex face p nearest to x (x in p's plane): x itself
// when inside, else the nearest point of the nearest edge.
Vec3 clamp_to_face(const scene::Polygon& p, const Vec3& n, const Vec3& x) {
  bool inside = true;
  for (std::size_t i = 0; i < p.size() && inside; ++i)
    inside = scene::dot(scene::cross(p[(i + 1) % p.size()] - p[i], x - p[i]), n) >= 0;
  if (inside) return x;
  Vec3 best = p[0];
  double best_d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec3 a = p[i], e = p[(i + 1) % p.size()] - a;
    const double t = std::clamp(scene::dot(x - a, e) / scene::dot(e, e), 0.0, 1.0);
    const Vec3 q = a + t * e;
    const double d = scene::dot(x - q, x - q);
    if (d < best_d) best_d = d, best = q;
  }
  return best;
}

}  // namespace

RayScene::RayScene(const scene::Scene& scene) : scene_(scene) {
  device_ = rtcNewDevice(nullptr);
  if (!device_) throw Error("embree", "cannot create an Embree device");
  rtc_ = rtcNewScene(device_);
  rtcSetSceneFlags(rtc_, RTC_SCENE_FLAG_ROBUST);
  rtcSetSceneBuildQuality(rtc_, RTC_BUILD_QUALITY_HIGH);
  std::size_t corners = 0, triangles = 0;
  for (const auto& f : scene.faces) {
    corners += f.vertices.size();
    triangles += f.vertices.size() - 2;
  }
  RTCGeometry geom = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                        3 * sizeof(float), corners));
  auto* t = static_cast<unsigned*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                           3 * sizeof(unsigned), triangles));
  check_device(device_, "allocate the geometry");
  double extent = 0;
  unsigned base = 0;
  for (std::size_t fi = 0; fi < scene.faces.size(); ++fi) {
    const auto& p = scene.faces[fi].vertices;
    for (const auto& q : p) {
      for (int c = 0; c < 3; ++c) *v++ = float(q[c]);
      extent = std::max({extent, std::abs(q[0]), std::abs(q[1]), std::abs(q[2])});
    }
    for (unsigned k = 1; k + 1 < p.size(); ++k) {
      *t++ = base;
      *t++ = base + k;
      *t++ = base + k + 1;
      triangle_face_.push_back(std::int32_t(fi));
    }
    base += unsigned(p.size());
    face_normal_.push_back(scene::normalize(scene::newell_normal(p)));
  }
  offset_ = 1e-5 * std::max(extent, 1.0);
  rtcCommitGeometry(geom);
  rtcAttachGeometry(rtc_, geom);
  rtcReleaseGeometry(geom);
  rtcCommitScene(rtc_);
  check_device(device_, "build the scene");
}

RayScene::~RayScene() {
  if (rtc_) rtcReleaseScene(rtc_);
  if (device_) rtcReleaseDevice(device_);
}

SurfaceHit RayScene::intersect(const Vec3& o, const Vec3& d) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit rh{};
  rh.ray.org_x = float(o[0]), rh.ray.org_y = float(o[1]), rh.ray.org_z = float(o[2]);
  rh.ray.dir_x = float(d[0]), rh.ray.dir_y = float(d[1]), rh.ray.dir_z = float(d[2]);
  rh.ray.tnear = 0;
  rh.ray.tfar = std::numeric_limits<float>::infinity();
  rh.ray.mask = ~0u;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(rtc_, &context, &rh);
  SurfaceHit hit;
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return hit;
  hit.face = triangle_face_[rh.hit.primID];
  Vec3 n = face_normal_[std::size_t(hit.face)];
  // Intersect in double with the face's exact plane: the float hit point
  // can sit on either side of it.
  const Vec3& p0 = scene_.faces[std::size_t(hit.face)].vertices[0];
  const double dn = scene::dot(d, n);
  const double s = dn != 0 ? scene::dot(p0 - o, n) / dn : double(rh.ray.tfar);
  // Embree's single-precision test may pick a face whose exact plane the
  // ray meets just outside it (at a crease, behind the neighbour face):
  // keep the shading point on the face, or shadow rays start behind walls.
  hit.x = clamp_to_face(scene_.faces[std::size_t(hit.face)].vertices, n, o + s * d);
  hit.n = dn > 0 ? -n : n;
  return hit;
}

bool RayScene::occluded(const Vec3& a, const Vec3& b) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRay ray{};
  const Vec3 d = b - a;
  ray.org_x = float(a[0]), ray.org_y = float(a[1]), ray.org_z = float(a[2]);
  ray.dir_x = float(d[0]), ray.dir_y = float(d[1]), ray.dir_z = float(d[2]);
  ray.tnear = float(offset_ / std::max(scene::norm(d), offset_));
  ray.tfar = 1.0f - 1e-4f;
  ray.mask = ~0u;
  rtcOccluded1(rtc_, &context, &ray);
  return ray.tfar < 0;
}

}  // namespace nvis::shadows

namespace nvis::shadows {

void RayScene::occluded_packet(const Vec3& a, const Vec3* targets, int count, bool* blocked) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  alignas(32) int valid[kPacket];
  RTCRay8 rays{};
  for (int i = 0; i < kPacket; ++i) {
    valid[i] = i < count ? -1 : 0;
    const Vec3 d = i < count ? targets[i] - a : Vec3{0, 0, 1};
    rays.org_x[i] = float(a[0]), rays.org_y[i] = float(a[1]), rays.org_z[i] = float(a[2]);
    rays.dir_x[i] = float(d[0]), rays.dir_y[i] = float(d[1]), rays.dir_z[i] = float(d[2]);
    // Skip what lies within offset() of the origin: a shading point on a
    // crease sits exactly on the neighbouring face, which must not block.
    rays.tnear[i] = float(offset_ / std::max(scene::norm(d), offset_));
    rays.tfar[i] = 1.0f - 1e-4f;
    rays.mask[i] = ~0u;
    rays.time[i] = 0;
  }
  rtcOccluded8(valid, rtc_, &context, &rays);
  for (int i = 0; i < count; ++i) blocked[i] = rays.tfar[i] < 0;
}

}  // namespace nvis::shadows
