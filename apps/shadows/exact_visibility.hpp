#pragma once
// The exact method's LightVisibility (seed paper, Sect. 5.2.1): one
// line-space visibility structure per (light, receiver) pair with a
// non-empty shaft, made on first use (std::call_once per pair), or ahead by
// build(), or adopted from a cache file. With precompute = all each
// structure is the whole tree; with precompute = visible it is a lazy tree
// (visibility/tree/lazy.hpp) that expand() grows along the lines from the
// points the camera's pixels see, so the render's walks find every leaf
// they reach built. visible_parts() answers with the pair's RegionQuery:
// the visible convex pieces of the light from x.
#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "nvis/visibility/region/region.hpp"
#include "nvis/visibility/tree/build.hpp"
#include "nvis/visibility/tree/collapse.hpp"
#include "nvis/visibility/tree/lazy.hpp"
#include "nvis/visibility/tree/serialize.hpp"
#include "shadows/exact_cache.hpp"
#include "shadows/exact_counts.hpp"
#include "shadows/exact_pairs.hpp"

namespace nvis::shadows {

template <class K>
class ExactVisibility final : public scene::LightVisibility, public ExactCounter {
 public:
  using Structure = VisibilityStructure<K, 3>;
  using Lazy = LazyVisibility<K, 3>;

  // `lazy`: each pair's tree is grown by expand() (precompute = visible).
  ExactVisibility(const scene::Scene& s, bool lazy)
      : scene_(s), index_(s.faces), slots_(new Slot[s.lights.size() * s.faces.size()]), lazy_(lazy) {}

  std::size_t pairs() const { return scene_.lights.size() * scene_.faces.size(); }

  void visible_parts(std::size_t light, std::size_t receiver, const scene::Vec3& x,
                     std::vector<scene::Polygon>& out) const override {
    const Slot& slot = build(light * scene_.faces.size() + receiver);
    if (slot.kind == PairKind::Unoccluded) out.push_back(scene_.lights[light].vertices);
    if (slot.kind != PairKind::Structure) return;
    for (const auto& r : slot.query->query_near(x.array()).regions) {
      scene::Polygon p;
      for (const auto& v : r) p.push_back({v[0], v[1], v[2]});
      out.push_back(std::move(p));
    }
  }

  double visible_solid_angle(std::size_t light, std::size_t receiver, const scene::Vec3& x,
                             const scene::Vec3& n) const override {
    const Slot& slot = build(light * scene_.faces.size() + receiver);
    if (slot.kind == PairKind::Unoccluded)
      return scene::projected_solid_angle_of(x, n, scene_.lights[light].vertices);
    double phi = 0;
    if (slot.kind == PairKind::Structure)
      slot.query->visit_near(x.array(),
                             [&](const auto& piece) { phi += scene::projected_solid_angle_of(x, n, piece); });
    return phi;
  }

  // Makes pair i (light i / faces, receiver i % faces) unless it is made.
  const auto& build(std::size_t i) const {
    Slot& slot = slots_[i];
    std::call_once(slot.once, [&] { timed([&] { make(i, slot); }); });
    return slot;
  }

  // Grows pair i's lazy tree along the lines from each point to the light,
  // as visible_parts() will walk them. One thread per pair, before any
  // visible_parts() of it.
  void expand(std::size_t i, const std::vector<scene::Vec3>& points) {
    build(i);
    Slot& slot = slots_[i];
    if (!slot.lazy) return;
    timed([&] {
      // A tree even for a pair one pixel sees: a root left pending is
      // answered by taking every blocker in the chart at each query
      // (region_filter.hpp), which fragments the light as the tree does
      // but without its pruning, and the render pays it (lion scene, 1,083
      // such pairs: exact render 320 s of CPU with them pending, 2.2 s with
      // their trees).
      for (const auto& x : points) slot.lazy->expand_near(x.array());
      slot.lazy->seal();
      slot.query = &slot.lazy->query();
      const std::size_t nodes = slot.lazy->stats().inner_nodes;
      inner_nodes_ += nodes - slot.inner_nodes;
      slot.inner_nodes = nodes;
    });
  }

  // Installs what a cache file holds for pair i (before any query of it).
  void adopt(std::size_t i, PairKind kind, const std::string& data) {
    Slot& slot = slots_[i];
    std::call_once(slot.once, [&] {
      if (kind == PairKind::Structure) install(slot, deserialize_visibility<K, 3>(data, false));
      slot.kind = kind;
      ++built_;
    });
  }

  // Pair i's kind and, for a structure, its serialization; builds it first.
  PairKind stored(std::size_t i, std::string& data) const {
    const Slot& slot = build(i);
    if (slot.kind == PairKind::Structure) data = serialize_visibility(*slot.structure);
    return slot.kind;
  }

  ExactCounts counts() const override {
    return {pairs(), built_.load(), structures_.load(), inner_nodes_.load(), 1e-9 * double(build_ns_.load())};
  }

 private:
  struct Slot {
    std::once_flag once;
    PairKind kind = PairKind::Unlit;
    std::unique_ptr<Structure> structure;  // precompute = all
    std::unique_ptr<Lazy> lazy;            // precompute = visible
    std::unique_ptr<RegionQuery<K, 3>> own_query;
    const RegionQuery<K, 3>* query = nullptr;
    std::size_t inner_nodes = 0;
  };

  template <class F>
  void timed(F f) const {
    const auto start = std::chrono::steady_clock::now();
    f();
    build_ns_ += std::uint64_t(
        std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - start)
            .count());
  }

  void make(std::size_t i, Slot& slot) const {
    const std::size_t light = i / scene_.faces.size(), receiver = i % scene_.faces.size();
    const scene::Polygon& t = scene_.faces[receiver].vertices;
    if (shaft_nonempty(scene_.lights[light], t)) {
      const auto occluders = candidate_occluders(scene_, index_, light, receiver);
      slot.kind = occluders.empty() ? PairKind::Unoccluded : PairKind::Structure;
      const auto a = points_of(scene_.lights[light].vertices), b = points_of(t);
      // The occluders nearest the light first (occluder_order.hpp).
      BuildOptions options;
      options.nearest_a = true;
      if (!occluders.empty() && lazy_) {
        // Cells are freed as leaves are done: the render needs planes and labels.
        slot.lazy = std::make_unique<Lazy>(a, b, occluders, options, false);
        slot.query = &slot.lazy->query();
        ++structures_;
      } else if (!occluders.empty()) {
        install(slot, build_visibility<K, 3>(a, b, occluders, options));
      }
    }
    ++built_;
  }

  void install(Slot& slot, Structure s) const {
    slot.structure = std::make_unique<Structure>(std::move(s));
    slot.structure->cells.clear();  // the query needs only planes and labels
    collapse_uniform_subtrees(*slot.structure);
    slot.own_query = std::make_unique<RegionQuery<K, 3>>(*slot.structure);
    slot.query = slot.own_query.get();
    inner_nodes_ += slot.structure->stats.inner_nodes;
    ++structures_;
  }

  const scene::Scene& scene_;
  OccluderIndex index_;
  std::unique_ptr<Slot[]> slots_;
  bool lazy_ = false;
  mutable std::atomic<std::size_t> built_{0}, structures_{0}, inner_nodes_{0};
  mutable std::atomic<std::uint64_t> build_ns_{0};
};

}  // namespace nvis::shadows
