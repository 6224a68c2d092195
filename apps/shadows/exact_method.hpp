#pragma once
// The plug for the exact method (line-space visibility, Sect. 5): build
// whatever the method needs for a scene, and return it as a
// LightVisibility. exact_method.cpp holds the implementation
// (exact_visibility.hpp: one line-space structure per light/receiver pair).
#include <cstddef>
#include <memory>
#include <string>

#include "shadows/exact_counts.hpp"
#include "shadows/render.hpp"
#include "shadows/scene/light_visibility.hpp"
#include "shadows/scene/scene.hpp"

namespace nvis::shadows {

struct ExactOptions {
  std::string kernel = "filtered";  // filtered | exact | double
  std::string precompute = "all";   // all, or visible: only the pairs and cells the frame reaches
  std::string cache;                // file for the precomputation, or empty
  int threads = 0;
  const Frame* frame = nullptr;  // for precompute = visible
};

struct ExactMethod {
  std::unique_ptr<scene::LightVisibility> visibility;
  double precompute_seconds = 0;    // 0 when loaded from the cache
  std::size_t bsp_inner_nodes = 0;  // over all (light, receiver) trees
  bool from_cache = false;
  const ExactCounter* counter = nullptr;  // into *visibility: counts after lazy builds
};

ExactMethod make_exact_method(const scene::Scene& scene, const ExactOptions& options);

}  // namespace nvis::shadows
