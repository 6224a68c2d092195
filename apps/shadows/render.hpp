#pragma once
// The two renderers of direct illumination from polygonal Lambertian
// lights, sharing one primary-visibility pass (a Frame):
//  - shade_sampled: stratified sampling of each light, N shadow rays per
//    light per pixel, traced with Embree (the production baseline);
//  - shade_exact: the visible parts of each light from a LightVisibility,
//    each integrated by Lambert's formula (scene/irradiance.hpp).
// Outgoing radiance is albedo / pi * irradiance (diffuse, direct light only).
#include <cstdint>
#include <vector>

#include "shadows/image.hpp"
#include "shadows/light_sampler.hpp"
#include "shadows/ray_scene.hpp"
#include "shadows/scene/light_visibility.hpp"
#include "shadows/scene/scene.hpp"

namespace nvis::shadows {

struct RenderOptions {
  int threads = 0;         // 0: all cores
  std::uint64_t seed = 1;  // sampling; the image is a function of it
  bool progress = true;    // bar on stderr for runs over a second
};

struct Frame {
  int width = 0, height = 0;
  std::vector<SurfaceHit> hits;     // per pixel
  std::vector<std::int32_t> light;  // per pixel: the light seen directly, or -1
};

Frame trace_primary(const scene::Scene& s, const RayScene& rays, const RenderOptions& o);
Image shade_sampled(const scene::Scene& s, const RayScene& rays, const Frame& f, int spp,
                    const RenderOptions& o);
Image shade_exact(const scene::Scene& s, const Frame& f, const scene::LightVisibility& vis,
                  const RenderOptions& o);

// The per-point estimators the images are made of, for tests.
// Stratified: floor(sqrt N)^2 jittered strata, the remaining samples uniform.
scene::Vec3 sampled_irradiance(const scene::Scene& s, const RayScene& rays, const SurfaceHit& hit,
                               std::size_t light, int spp, Pcg32& rng);
scene::Vec3 exact_irradiance(const scene::Scene& s, const SurfaceHit& hit, std::size_t light,
                             const scene::LightVisibility& vis);

}  // namespace nvis::shadows
