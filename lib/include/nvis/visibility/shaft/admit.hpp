#pragma once
// The blockers of a shaft piece that survive culling (docs/visibility.md,
// "Construction"), in the order the builder inserts them. A (piece,
// occluder) pair is dropped when O' is empty or lies outside conv(A u B)
// (make_blocker), or, with `cull`, when neither sign class of the blocker
// can meet the piece's minimal polytope: some hyperplane has no vertex of
// the polytope strictly on its positive side and some none strictly on its
// negative side. Both the builder (builder.hpp) and the lazy pre-pass
// (sampled.hpp) start from this list, so they see the same occluders.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include "nvis/kernels/budget.hpp"
#include "nvis/visibility/shaft/blocker.hpp"
#include "nvis/visibility/tree/bsp.hpp"
#include "nvis/visibility/tree/cell_sides.hpp"
#include "nvis/visibility/tree/occluder_order.hpp"

namespace nvis {

// Bit 1: the cell may meet the blocker's class + (every hyperplane has a
// vertex of the cell strictly on its positive side); bit 2: class -.
template <class K, std::size_t n>
int possible_classes(const LineCone<K, n>& c, const Blocker<K, n>& b) {
  bool plus = true, minus = true;
  for (std::size_t k = 0; k < b.planes.size() && (plus || minus); ++k) {
    const Sides sd = strict_sides<K, line_space_dim<n>>(b.planes[k], c.vertices());
    plus = plus && sd.positive;
    minus = minus && sd.negative;
  }
  return (plus ? 1 : 0) | (minus ? 2 : 0);
}

// The blocker of occluder o for piece p, or nullopt when it is culled
// (counted in `stats`).
template <class K, std::size_t n>
std::optional<Blocker<K, n>> admit_blocker(const VisibilityStructure<K, n>& s, std::size_t p, std::uint32_t o,
                                           BuildStats& stats) {
  charge_budget();  // budget.hpp: linear in the occluders, but each clips a face
  const auto& piece = s.shaft.pieces[p];
  auto b = make_blocker<K, n>(s.shaft, piece, s.occluders[o], s.options.cull);
  if (!b) {
    ++stats.culled_empty;
    return std::nullopt;
  }
  if (s.options.cull && possible_classes<K, n>(piece.cone, *b) == 0) {
    ++stats.culled_shaft;
    return std::nullopt;
  }
  return b;
}

// The admitted blockers of piece p, the biggest blockers first when
// options.order is set (occluder_order.hpp; the nearest A first with
// options.nearest_a), else in input order.
template <class K, std::size_t n>
std::vector<AdmittedBlocker<K, n>> admitted_blockers(const VisibilityStructure<K, n>& s, std::size_t p,
                                                     BuildStats& stats) {
  std::vector<AdmittedBlocker<K, n>> out;
  for (std::uint32_t o = 0; o < s.occluders.size(); ++o)
    if (auto b = admit_blocker<K, n>(s, p, o, stats)) out.push_back({o, std::move(*b)});
  if (!s.options.order) return out;
  std::vector<Face<n>> faces;
  for (const auto& a : out) faces.push_back(s.occluders[a.occluder]);
  std::vector<AdmittedBlocker<K, n>> sorted;
  const auto order = s.options.nearest_a ? nearest_order<n>(s.a_points, faces)
                                         : occluder_order<n>(s.a_points, s.b_points, faces);
  for (const std::uint32_t k : order) sorted.push_back(std::move(out[k]));
  return sorted;
}

// The admitted blockers of every piece of s.
template <class K, std::size_t n>
std::vector<std::vector<AdmittedBlocker<K, n>>> admitted_per_piece(const VisibilityStructure<K, n>& s,
                                                                   BuildStats& stats) {
  std::vector<std::vector<AdmittedBlocker<K, n>>> out;
  for (std::size_t p = 0; p < s.shaft.pieces.size(); ++p) out.push_back(admitted_blockers<K, n>(s, p, stats));
  return out;
}

}  // namespace nvis
