#include "shadows/exact_method.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/partitioner.h>
#include <tbb/task_arena.h>

#include <chrono>
#include <cstdio>
#include <filesystem>

#include "nvis/instances.hpp"
#include "nvis/kernels/error.hpp"
#include "nvis/kernels/kernels.hpp"
#include "shadows/exact_visibility.hpp"
#include "shadows/progress.hpp"
#include "shadows/ray_scene.hpp"
#include "shadows/scene/hash.hpp"
#include "shadows/threads.hpp"

namespace nvis::shadows {

namespace {

// job(i) for every pair on `threads` threads. Pairs are handed out one at
// a time (grain 1, simple partitioner): their costs differ by orders of
// magnitude, so chunks would leave threads idle. TBB cancels the other
// jobs at the first exception and rethrows it here.
template <class Job>
void for_each_pair(std::size_t count, int threads, const char* label, Job job) {
  Progress progress(label, count, "pairs");
  tbb::task_arena arena(thread_count(threads));
  arena.execute([&] {
    tbb::parallel_for(
        tbb::blocked_range<std::size_t>(0, count, 1),
        [&](const tbb::blocked_range<std::size_t>& r) {
          for (std::size_t i = r.begin(); i != r.end(); ++i) {
            job(i);
            progress.advance();
          }
        },
        tbb::simple_partitioner());
  });
  progress.finish();
}

template <class K>
void build_all(const ExactVisibility<K>& vis, int threads) {
  for_each_pair(vis.pairs(), threads, "exact precomputation", [&](std::size_t i) { vis.build(i); });
}

// The points each pair is asked about: every pixel's surface point, for
// each light that can reach it, as shade_exact asks. A receiver whose
// pixels all have the light below their horizon (a back face of a closed
// mesh, from the light) is never built.
std::vector<std::vector<scene::Vec3>> points_by_pair(const scene::Scene& s, const Frame& f) {
  std::vector<std::vector<scene::Vec3>> out(s.lights.size() * s.faces.size());
  for (std::size_t i = 0; i < f.hits.size(); ++i) {
    const SurfaceHit& hit = f.hits[i];
    if (f.light[i] >= 0 || hit.face < 0) continue;
    for (std::size_t l = 0; l < s.lights.size(); ++l)
      if (s.lights[l].reaches(hit.x, hit.n)) out[l * s.faces.size() + std::size_t(hit.face)].push_back(hit.x);
  }
  return out;
}

// Grows each pair's lazy tree along the lines its pixels' points send to
// the light (precompute = visible).
template <class K>
void build_visible(ExactVisibility<K>& vis, const scene::Scene& s, const Frame& f, int threads) {
  const auto points = points_by_pair(s, f);
  std::vector<std::size_t> seen;
  for (std::size_t i = 0; i < points.size(); ++i)
    if (!points[i].empty()) seen.push_back(i);
  std::fprintf(stderr, "exact: %zu of %zu (light, receiver) pairs reach the frame's pixels\n", seen.size(),
               points.size());
  for_each_pair(seen.size(), threads, "exact precomputation",
                [&](std::size_t k) { vis.expand(seen[k], points[seen[k]]); });
}

template <class K>
CacheKey cache_key(const scene::Scene& s) {
  return {scene::geometry_hash(s), K::certified, std::uint32_t(s.lights.size()),
          std::uint32_t(s.faces.size())};
}

// Deserializing rebuilds each pair's shaft, which costs as much as a
// small precomputation: it runs on all threads too.
template <class K>
bool load(ExactVisibility<K>& vis, const scene::Scene& s, const std::string& path, int threads) {
  if (path.empty() || !std::filesystem::exists(path)) return false;
  const auto entries = read_cache(path, cache_key<K>(s));
  if (!entries) {
    std::fprintf(stderr, "exact: %s is for another scene or kernel; rebuilding it\n", path.c_str());
    return false;
  }
  for_each_pair(entries->size(), threads, "exact cache", [&](std::size_t i) {
    try {
      vis.adopt(i, (*entries)[i].kind, (*entries)[i].data);
    } catch (const Error& e) {
      throw Error("shadows.cache_damaged",
                  path + ": pair " + std::to_string(i) + ": " + e.what() + "; delete the file to rebuild");
    }
  });
  return true;
}

template <class K>
void save(const ExactVisibility<K>& vis, const scene::Scene& s, const std::string& path) {
  std::vector<CacheEntry> entries(vis.pairs());
  for (std::size_t i = 0; i < entries.size(); ++i) entries[i].kind = vis.stored(i, entries[i].data);
  write_cache(path, cache_key<K>(s), entries);
}

template <class K>
ExactMethod make(const scene::Scene& s, const ExactOptions& o) {
  const bool visible = o.precompute == "visible";
  auto vis = std::make_unique<ExactVisibility<K>>(s, visible);
  ExactMethod m;
  // A lazy tree is made for one view: it is not cached.
  m.from_cache = !visible && load(*vis, s, o.cache, o.threads);
  const auto start = std::chrono::steady_clock::now();
  // Without a frame, a lazy pair is made when first asked about, and its
  // queries subtract the blockers its tree has not taken (lazy.hpp).
  if (visible) {
    if (o.frame) build_visible(*vis, s, *o.frame, o.threads);
  } else if (!m.from_cache) {
    build_all(*vis, o.threads);
    if (!o.cache.empty()) save(*vis, s, o.cache);
  }
  if (!m.from_cache)
    m.precompute_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  m.bsp_inner_nodes = vis->counts().inner_nodes;
  m.counter = vis.get();
  m.visibility = std::move(vis);
  return m;
}

}  // namespace

ExactMethod make_exact_method(const scene::Scene& scene, const ExactOptions& options) {
  if (options.precompute != "all" && options.precompute != "visible")
    throw Error("shadows.precompute",
                "--precompute must be all or visible, not '" + options.precompute + "'");
  if (options.kernel == "filtered") return make<Filtered>(scene, options);
  if (options.kernel == "exact") return make<Exact>(scene, options);
  if (options.kernel == "double") return make<Double>(scene, options);
  throw Error("shadows.kernel", "--kernel must be filtered, exact or double, not '" + options.kernel + "'");
}

}  // namespace nvis::shadows
