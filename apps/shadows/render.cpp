#include "shadows/render.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <thread>

#include "shadows/camera.hpp"
#include "shadows/progress.hpp"
#include "shadows/scene/irradiance.hpp"
#include "shadows/threads.hpp"

namespace nvis::shadows {

using scene::Vec3;

namespace {

// Runs row(y) for every row on the requested number of threads.
template <class Row>
void for_rows(int height, const RenderOptions& o, const std::string& label, Row row) {
  Progress progress(label, std::uint64_t(height), "rows");
  tbb::task_arena arena(thread_count(o.threads));
  arena.execute([&] {
    tbb::parallel_for(tbb::blocked_range<int>(0, height, 1), [&](const tbb::blocked_range<int>& r) {
      for (int y = r.begin(); y != r.end(); ++y) {
        row(y);
        if (o.progress) progress.advance();
      }
    });
  });
  progress.finish();
}

// Distance along the ray to the emitting side of a light, or infinity.
double light_distance(const scene::AreaLight& light, const Vec3& o, const Vec3& d) {
  const Vec3 n = scene::newell_normal(light.vertices);
  const double dn = scene::dot(d, n);
  if (dn == 0 || !light.emits_towards(o)) return std::numeric_limits<double>::infinity();
  const double t = scene::dot(light.vertices[0] - o, n) / dn;
  if (t <= 0) return std::numeric_limits<double>::infinity();
  const Vec3 p = o + t * d;
  const auto& v = light.vertices;
  for (std::size_t i = 0; i < v.size(); ++i)
    if (scene::dot(scene::cross(v[(i + 1) % v.size()] - v[i], p - v[i]), n) < 0)
      return std::numeric_limits<double>::infinity();
  return t;
}

// Stratified estimate of E / L: jittered strata first, then uniform
// samples; shadow rays go in packets of RayScene::kPacket.
double estimate_phi(const LightSampler& sampler, const RayScene& rays, const SurfaceHit& hit, int spp,
                    Pcg32& rng) {
  const int k = int(std::sqrt(double(spp)));
  const int strata = k * k;
  const Vec3 lifted = hit.x + rays.offset() * hit.n;
  Vec3 targets[RayScene::kPacket];
  double weight[RayScene::kPacket];
  bool blocked[RayScene::kPacket];
  double sum = 0;
  int pending = 0;
  const auto flush = [&] {
    rays.occluded_packet(lifted, targets, pending, blocked);
    for (int i = 0; i < pending; ++i)
      if (!blocked[i]) sum += weight[i];
    pending = 0;
  };
  for (int j = 0; j < spp; ++j) {
    double u = rng.uniform(), v = rng.uniform();
    if (j < strata) u = (j % k + u) / k, v = (j / k + v) / k;
    const Vec3 y = sampler.point(u, v);
    const Vec3 d = y - hit.x;
    const double r2 = scene::dot(d, d);
    const double cx = scene::dot(hit.n, d);
    if (cx <= 0 || r2 == 0) continue;  // below the horizon: no contribution
    targets[pending] = y;
    weight[pending] = cx * std::abs(scene::dot(sampler.normal(), d)) / (r2 * r2);
    if (++pending == RayScene::kPacket) flush();
  }
  if (pending) flush();
  return sum * sampler.area() / spp;
}

Vec3 estimate(const scene::AreaLight& light, const LightSampler& sampler, const RayScene& rays,
              const SurfaceHit& hit, int spp, Pcg32& rng) {
  if (!light.emits_towards(hit.x)) return {0, 0, 0};
  return estimate_phi(sampler, rays, hit, spp, rng) * light.radiance;
}

Vec3 reflected(const scene::Scene& s, const SurfaceHit& hit, const Vec3& irradiance) {
  return (1.0 / std::numbers::pi) * (s.meshes[s.faces[std::size_t(hit.face)].mesh].albedo * irradiance);
}

Rgb to_rgb(const Vec3& v) {
  return {float(v[0]), float(v[1]), float(v[2])};
}

// The pixel's radiance if it sees a light or nothing; false if it needs shading.
bool unshaded(const scene::Scene& s, const Frame& f, std::size_t i, Rgb& out) {
  if (f.light[i] >= 0) {
    out = to_rgb(s.lights[std::size_t(f.light[i])].radiance);
    return true;
  }
  if (f.hits[i].face < 0) {
    out = {0, 0, 0};
    return true;
  }
  return false;
}

}  // namespace

Frame trace_primary(const scene::Scene& s, const RayScene& rays, const RenderOptions& o) {
  const CameraRays camera(s.camera);
  Frame f;
  f.width = s.camera.width;
  f.height = s.camera.height;
  f.hits.resize(std::size_t(f.width) * std::size_t(f.height));
  f.light.assign(f.hits.size(), -1);
  for_rows(f.height, o, "primary rays", [&](int y) {
    for (int x = 0; x < f.width; ++x) {
      const std::size_t i = std::size_t(y) * std::size_t(f.width) + std::size_t(x);
      const Vec3 d = camera.direction(x, y);
      f.hits[i] = rays.intersect(camera.origin(), d);
      double t = f.hits[i].face >= 0 ? scene::norm(f.hits[i].x - camera.origin())
                                     : std::numeric_limits<double>::infinity();
      for (std::size_t l = 0; l < s.lights.size(); ++l) {
        const double tl = light_distance(s.lights[l], camera.origin(), d);
        if (tl < t) t = tl, f.light[i] = std::int32_t(l);
      }
    }
  });
  return f;
}

Vec3 sampled_irradiance(const scene::Scene& s, const RayScene& rays, const SurfaceHit& hit, std::size_t light,
                        int spp, Pcg32& rng) {
  const LightSampler sampler(s.lights[light].vertices);
  return estimate(s.lights[light], sampler, rays, hit, spp, rng);
}

Vec3 exact_irradiance(const scene::Scene& s, const SurfaceHit& hit, std::size_t light,
                      const scene::LightVisibility& vis) {
  if (!s.lights[light].reaches(hit.x, hit.n)) return {0, 0, 0};
  return vis.visible_solid_angle(light, std::size_t(hit.face), hit.x, hit.n) * s.lights[light].radiance;
}

Image shade_sampled(const scene::Scene& s, const RayScene& rays, const Frame& f, int spp,
                    const RenderOptions& o) {
  std::vector<LightSampler> samplers;
  for (const auto& l : s.lights) samplers.emplace_back(l.vertices);
  Image image(f.width, f.height);
  for_rows(f.height, o, std::to_string(spp) + " spp", [&](int y) {
    for (int x = 0; x < f.width; ++x) {
      const std::size_t i = std::size_t(y) * std::size_t(f.width) + std::size_t(x);
      if (unshaded(s, f, i, image.pixels[i])) continue;
      Pcg32 rng(o.seed, i);
      Vec3 e{0, 0, 0};
      for (std::size_t l = 0; l < s.lights.size(); ++l)
        e = e + estimate(s.lights[l], samplers[l], rays, f.hits[i], spp, rng);
      image.pixels[i] = to_rgb(reflected(s, f.hits[i], e));
    }
  });
  return image;
}

Image shade_exact(const scene::Scene& s, const Frame& f, const scene::LightVisibility& vis,
                  const RenderOptions& o) {
  Image image(f.width, f.height);
  for_rows(f.height, o, "exact", [&](int y) {
    for (int x = 0; x < f.width; ++x) {
      const std::size_t i = std::size_t(y) * std::size_t(f.width) + std::size_t(x);
      if (unshaded(s, f, i, image.pixels[i])) continue;
      Vec3 e{0, 0, 0};
      for (std::size_t l = 0; l < s.lights.size(); ++l) e = e + exact_irradiance(s, f.hits[i], l, vis);
      image.pixels[i] = to_rgb(reflected(s, f.hits[i], e));
    }
  });
  return image;
}

}  // namespace nvis::shadows
