#pragma once
// The exact method's LightVisibility (seed paper, Sect. 5.2.1): one
// line-space visibility structure per (light, receiver) pair with a
// non-empty shaft, built on first use (std::call_once per pair, so renders
// on many threads build each pair once and only for receivers they shade),
// or built ahead by build(), or adopted from a cache file. visible_parts()
// answers with the pair's RegionQuery: the visible convex pieces of the
// light from x.
#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>

#include "nvis/visibility/build.hpp"
#include "nvis/visibility/region.hpp"
#include "nvis/visibility/serialize.hpp"
#include "shadows/exact_cache.hpp"
#include "shadows/exact_counts.hpp"
#include "shadows/exact_pairs.hpp"

namespace nvis::shadows {

template <class K>
class ExactVisibility final : public scene::LightVisibility, public ExactCounter {
 public:
  using Structure = VisibilityStructure<K, 3>;

  explicit ExactVisibility(const scene::Scene& s)
      : scene_(s), index_(s.faces), slots_(new Slot[s.lights.size() * s.faces.size()]) {}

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

  // Builds pair i (light i / faces, receiver i % faces) unless it is built.
  const auto& build(std::size_t i) const {
    Slot& slot = slots_[i];
    std::call_once(slot.once, [&] { make(i, slot); });
    return slot;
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
    std::unique_ptr<Structure> structure;
    std::unique_ptr<RegionQuery<K, 3>> query;
  };

  void make(std::size_t i, Slot& slot) const {
    const auto start = std::chrono::steady_clock::now();
    const std::size_t light = i / scene_.faces.size(), receiver = i % scene_.faces.size();
    const scene::Polygon& t = scene_.faces[receiver].vertices;
    if (shaft_nonempty(scene_.lights[light], t)) {
      const auto occluders = candidate_occluders(scene_, index_, light, receiver);
      slot.kind = occluders.empty() ? PairKind::Unoccluded : PairKind::Structure;
      if (!occluders.empty())
        install(slot, build_visibility<K, 3>(points_of(scene_.lights[light].vertices), points_of(t), occluders));
    }
    build_ns_ += std::uint64_t(
        std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - start).count());
    ++built_;
  }

  void install(Slot& slot, Structure s) const {
    slot.structure = std::make_unique<Structure>(std::move(s));
    slot.structure->cells.clear();  // the query needs only planes and labels
    slot.query = std::make_unique<RegionQuery<K, 3>>(*slot.structure);
    inner_nodes_ += slot.structure->stats.inner_nodes;
    ++structures_;
  }

  const scene::Scene& scene_;
  OccluderIndex index_;
  std::unique_ptr<Slot[]> slots_;
  mutable std::atomic<std::size_t> built_{0}, structures_{0}, inner_nodes_{0};
  mutable std::atomic<std::uint64_t> build_ns_{0};
};

}  // namespace nvis::shadows
