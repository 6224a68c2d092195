#pragma once
// The builder of the visibility structure (bsp.hpp): P_AB - U P_ABOi by BSP set
// operations (Naylor, Amanatides and Thibault 1990) with the Bajaj-Pascucci
// split. Each occluder that survives culling (admit.hpp) is inserted into
// every visible leaf of every piece, the biggest blockers first
// (occluder_order.hpp), depth-first: a leaf's visible parts take the next
// occluder before any other leaf does, so the lazy query can stop at the
// first leaves that settle it (build_tree_until), and an occluded leaf
// takes no more occluders.
// An occluder's blocked set is the union of two convex classes (all signs
// >= 0, all <= 0, blocker.hpp); a cell meets class s only if every
// hyperplane of the occluder has a vertex of the cell strictly on side s,
// which is checked before any split, so a cell the occluder cannot touch is
// left alone. A cell that meets both classes is split by the first
// hyperplane (the classes lie on opposite sides of it); then a chain of
// splits keeps the part on side s of each hyperplane in turn, leaving the
// other parts visible, and labels what remains occluded. New cells proven to
// hold no real line (grassmann.hpp) become empty leaves and are never split
// again. A hyperplane shared by several occluders (a common edge) is stored
// once (plane_table.hpp), and a cell below a node on it knows its side.
// Which planes are one is settled blocker by blocker, in the blockers'
// order (DistinctPlanes), so the tree does not depend on the order of the
// walk.
#include <cstddef>
#include <cstdint>
#include <deque>
#include <optional>
#include <tuple>
#include <vector>

#include "nvis/polytope/split.hpp"
#include "nvis/visibility/admit.hpp"
#include "nvis/visibility/bsp.hpp"
#include "nvis/visibility/cell_sides.hpp"
#include "nvis/visibility/grassmann.hpp"
#include "nvis/visibility/plane_table.hpp"

namespace nvis {

namespace detail {

template <class K, std::size_t n>
class BspBuilder {
 public:
  using Cell = LineCone<K, n>;
  static constexpr std::uint32_t none = UINT32_MAX;
  explicit BspBuilder(VisibilityStructure<K, n>& s) : s_(s) {}

  // `given[p]`, when present, is admitted_blockers(s, p, s.stats), already
  // computed (and counted) by the caller. Depth-first: a leaf takes the
  // blockers in order and each visible part of it goes on to the next, so a
  // leaf is done (occluded, or visible after the last blocker) long before
  // the tree is. `done(p, id)` is told each done leaf; when it returns true
  // the build stops there, with the tree unfinished, and build returns
  // false.
  template <class Done>
  bool build(std::vector<std::vector<AdmittedBlocker<K, n>>> given, Done&& done) {
    bool finished = true;
    for (std::uint32_t p = 0; p < s_.shaft.pieces.size() && finished; ++p) {
      s_.roots.push_back(add_leaf(s_.shaft.pieces[p].cone, none));
      const auto blockers = p < given.size() ? std::move(given[p]) : admitted_blockers<K, n>(s_, p, s_.stats);
      finished = build_piece(p, blockers, done);
    }
    count_nodes(s_);
    return finished;
  }

 private:
  using Admitted = AdmittedBlocker<K, n>;

  template <class Done>
  bool build_piece(std::uint32_t p, const std::vector<Admitted>& blockers, Done& done) {
    // Blockers are resolved in their order, each when a leaf first reaches
    // it, so every walk resolves the same planes alike, and blockers that no
    // leaf reaches (all occluded before) cost no exact plane key. A deque:
    // select() keeps a pointer to an element while later ones are added.
    std::deque<std::vector<SamePlane>> refs;
    const auto resolved = [&](std::size_t k) -> const std::vector<SamePlane>& {
      for (; refs.size() <= k; stored_.resize(distinct_.size())) {
        refs.emplace_back();
        const Admitted& a = blockers[refs.size() - 1];
        for (std::size_t j = 0; j < a.blocker.planes.size(); ++j)
          refs.back().push_back(distinct_.resolve(a.blocker.planes[j], flat_of(a, j)));
      }
      return refs[k];
    };
    // Leaves waiting for their next blocker, with its index: a stack, so
    // the walk is depth-first.
    std::vector<std::pair<std::uint32_t, std::size_t>> waiting;
    if (s_.nodes[s_.roots.back()].label == Label::Visible) waiting.emplace_back(s_.roots.back(), 0);
    const auto occluded = [this](std::size_t id) {
      return s_.nodes[id].leaf() && s_.nodes[id].label == Label::Occluded;
    };
    while (!waiting.empty()) {
      const auto [leaf, k] = waiting.back();
      waiting.pop_back();
      if (k == blockers.size()) {
        if (done(p, leaf)) return false;
        continue;
      }
      select(p, blockers[k], resolved(k));
      const std::size_t first = s_.nodes.size();
      insert(leaf);
      if (occluded(leaf) && done(p, leaf)) return false;
      for (std::size_t id = first; id < s_.nodes.size(); ++id)
        if (occluded(id) && done(p, std::uint32_t(id))) return false;
      for (auto it = visible_.rbegin(); it != visible_.rend(); ++it) waiting.emplace_back(*it, k + 1);
    }
    return true;
  }

  // The flat that plane j of a is dual to, when it is one of the occluder's
  // boundary flats through affine points (plane_table.hpp).
  const FlatPoints<n>* flat_of(const Admitted& a, std::size_t j) const {
    const auto& boundary = s_.occluders[a.occluder].boundary;
    const std::uint32_t id = a.blocker.ids[j];
    if (id >= boundary.size() || !affine_points<n>(boundary[id].points)) return nullptr;
    return &boundary[id].points;
  }

  void select(std::uint32_t p, const Admitted& a, const std::vector<SamePlane>& refs) {
    blocker_ = &a.blocker;
    piece_ = p;
    occluder_ = a.occluder;
    refs_ = &refs;
    visible_.clear();
  }

  // Where the class of the current blocker's plane k is stored in s_.planes
  // (nullopt before its first node), with the sign of plane k against it.
  std::optional<SamePlane> stored(std::size_t k) const {
    const SamePlane& r = (*refs_)[k];
    const Stored& at = stored_[r.index];
    if (at.index < 0) return std::nullopt;
    return SamePlane{std::uint32_t(at.index), r.sign * at.sign};
  }

  // The side of plane g that the cell of `leaf` lies on, when an ancestor
  // was split by g (the children of a split lie on the closed sides of its
  // plane); 0 when none was.
  int known_side(std::uint32_t leaf, std::uint32_t g) const {
    for (std::uint32_t c = leaf, a = parent_[c]; a != none; c = a, a = parent_[a])
      if (s_.nodes[a].plane == std::int32_t(g)) return s_.nodes[a].pos == c ? 1 : -1;
    return 0;
  }

  // The vertices' sides of the current blocker's plane k. A full-
  // dimensional cell on the closed positive side of a plane has a vertex
  // strictly on it, so a known side gives the answer without signs.
  Sides sides(const Cell& c, const Blocker<K, n>& b, std::size_t k, std::uint32_t leaf) const {
    if (const auto same = leaf != none ? stored(k) : std::nullopt)
      if (const int t = known_side(leaf, same->index) * same->sign) return Sides{t > 0, t < 0, true};
    return strict_sides<K, line_space_dim<n>>(b.planes[k], c.vertices());
  }

  // The sides of one cell's vertices of the current blocker's planes, each
  // computed at most once: classes() and trial() ask for the same planes
  // of the same part again (a triangle's first plane three times).
  struct CellSides {
    const Cell* cell;
    std::vector<std::optional<Sides>> at;
  };

  CellSides cell_sides(const Cell& c) const {
    return {&c, std::vector<std::optional<Sides>>(blocker_->planes.size())};
  }

  const Sides& side(CellSides& m, std::size_t k, std::uint32_t leaf) const {
    if (!m.at[k]) m.at[k] = sides(*m.cell, *blocker_, k, leaf);
    return *m.at[k];
  }

  // Bit 1: the cell may meet class +; bit 2: class -. Planes from k0 on;
  // `leaf` is the cell's node (or its ancestor in the tree).
  int classes(CellSides& m, std::size_t k0, std::uint32_t leaf) const {
    bool plus = true, minus = true;
    for (std::size_t k = k0; k < blocker_->planes.size() && (plus || minus); ++k) {
      const Sides& sd = side(m, k, leaf);
      plus = plus && sd.positive;
      minus = minus && sd.negative;
    }
    return (plus ? 1 : 0) | (minus ? 2 : 0);
  }

  void insert(std::uint32_t leaf) {
    if (!s_.options.skip_uncut) return insert_plain(leaf);
    const Cell& c = *s_.cells[leaf];
    CellSides m = cell_sides(c);
    const int cls = classes(m, 0, leaf);
    if (cls == 1 || cls == 2) {
      const int sign = cls == 1 ? 1 : -1;
      if (auto steps = trial(std::move(m), sign, 0, leaf)) return commit(leaf, sign, *steps);
    } else if (cls == 3) {
      auto r = split(c, plane_vec(0));
      auto& pos = flipped(0) ? r.negative : r.positive;
      auto& neg = flipped(0) ? r.positive : r.negative;
      auto tp = pos ? trial(cell_sides(*pos), 1, 1, leaf) : std::nullopt,
           tn = neg ? trial(cell_sides(*neg), -1, 1, leaf) : std::nullopt;
      if (tp || tn) {
        const auto [p, q] = attach(leaf, {0, std::move(r.positive), std::move(r.negative)});
        tp ? commit(p, 1, *tp) : keep_visible(p);
        tn ? commit(q, -1, *tn) : keep_visible(q);
        return;
      }
    }
    visible_.push_back(leaf);
  }

  // Without skip_uncut: every hyperplane of the occluder becomes a node.
  void insert_plain(std::uint32_t leaf) {
    std::uint32_t part[2];
    std::tie(part[0], part[1]) = attach(leaf, split_step(*s_.cells[leaf], 0));
    for (int side = 0; side < 2; ++side) {
      std::uint32_t at = part[side];
      for (std::size_t k = 1; k < blocker_->planes.size() && s_.nodes[at].label != Label::Empty; ++k) {
        const auto [pos, neg] = attach(at, split_step(*s_.cells[at], k));
        keep_visible(side == 0 ? neg : pos);
        at = side == 0 ? pos : neg;
      }
      if (s_.nodes[at].label != Label::Empty) s_.nodes[at].label = Label::Occluded;
    }
  }

  // One split of a trial: the blocker's plane k and the two parts, on the
  // positive and negative sides of the plane as stored (plane_vec).
  struct Step {
    std::size_t k;
    std::optional<Cell> positive, negative;
  };

  Step split_step(const Cell& c, std::size_t k) const {
    auto r = split(c, plane_vec(k));
    return {k, std::move(r.positive), std::move(r.negative)};
  }

  // The splits that cut from the cell of `part` (a part of `leaf`'s cell)
  // its part on side `sign` of planes k0.. (class `sign` of the blocker),
  // or nullopt when that part is empty or holds no real line: then the
  // occluder blocks a null set of the cell, and the cell is left whole
  // instead of being fragmented into visible pieces for nothing.
  std::optional<std::vector<Step>> trial(CellSides part, int sign, std::size_t k0, std::uint32_t leaf) const {
    std::vector<Step> steps;
    steps.reserve(blocker_->planes.size());  // `part` points into it
    for (std::size_t k = k0; k < blocker_->planes.size(); ++k) {
      if ((classes(part, k, leaf) & (sign > 0 ? 1 : 2)) == 0) return std::nullopt;
      const Sides& sd = side(part, k, leaf);
      if (!(sign > 0 ? sd.negative : sd.positive)) continue;
      steps.push_back(split_step(*part.cell, k));
      const auto& kept = (sign > 0) != flipped(k) ? steps.back().positive : steps.back().negative;
      if (!kept || (s_.options.prune && misses_grassmannian<K, n>(*kept))) return std::nullopt;
      part = cell_sides(*kept);
    }
    return steps;
  }

  // Make the trial's splits nodes below `leaf`; the part kept last is occluded.
  void commit(std::uint32_t leaf, int sign, std::vector<Step>& steps) {
    for (auto& step : steps) {
      const auto [pos, neg] = attach(leaf, std::move(step));
      keep_visible(sign > 0 ? neg : pos);
      leaf = sign > 0 ? pos : neg;
    }
    s_.nodes[leaf].label = Label::Occluded;
  }

  void keep_visible(std::uint32_t leaf) {
    if (s_.nodes[leaf].label == Label::Visible) visible_.push_back(leaf);
  }

  // The hyperplane that the blocker's plane k is stored as, and whether it
  // is stored with the opposite orientation.
  const LineVec<K, n>& plane_vec(std::size_t k) const {
    const auto same = stored(k);
    return same ? s_.planes[same->index] : blocker_->planes[k];
  }
  bool flipped(std::size_t k) const {
    const auto same = stored(k);
    return same && same->sign < 0;
  }

  // Make `leaf` an inner node on the step's plane, with the step's parts as
  // children (an empty leaf for a missing part); returns the children on
  // the positive and negative sides of the blocker's plane.
  std::pair<std::uint32_t, std::uint32_t> attach(std::uint32_t leaf, Step step) {
    const std::int32_t g = plane_index(step.k);
    s_.cells[leaf].reset();
    const std::uint32_t pos = add_leaf(std::move(step.positive), leaf),
                        neg = add_leaf(std::move(step.negative), leaf);
    BspNode& node = s_.nodes[leaf];
    node.plane = g;
    node.pos = pos;
    node.neg = neg;
    if (flipped(step.k)) return {neg, pos};
    return {pos, neg};
  }

  std::uint32_t add_leaf(std::optional<Cell> cell, std::uint32_t parent) {
    const std::uint32_t id = static_cast<std::uint32_t>(s_.nodes.size());
    BspNode node;
    if (!cell || (s_.options.prune && misses_grassmannian<K, n>(*cell))) node.label = Label::Empty;
    s_.nodes.push_back(node);
    s_.cells.push_back(node.label == Label::Empty ? std::nullopt : std::move(cell));
    parent_.push_back(parent);
    return id;
  }

  // Stores plane k's class at its first node, as plane k itself.
  std::int32_t plane_index(std::size_t k) {
    const SamePlane& r = (*refs_)[k];
    Stored& at = stored_[r.index];
    if (at.index < 0) {
      at = {static_cast<std::int32_t>(s_.planes.size()), r.sign};
      s_.planes.push_back(blocker_->planes[k]);
      s_.sources.push_back({piece_, occluder_, blocker_->ids[k]});
    }
    return at.index;
  }

  // A class of equal planes in s_.planes: its index (-1 before its first
  // node) and the sign of the stored plane against the class's first member.
  struct Stored {
    std::int32_t index = -1;
    int sign = 1;
  };

  VisibilityStructure<K, n>& s_;
  const Blocker<K, n>* blocker_ = nullptr;
  const std::vector<SamePlane>* refs_ = nullptr;  // the current blocker's planes' classes
  DistinctPlanes<K, n> distinct_;
  std::vector<Stored> stored_;         // by class
  std::vector<std::uint32_t> parent_;  // by node id
  std::uint32_t piece_ = 0, occluder_ = 0;
  std::vector<std::uint32_t> visible_;
};

}  // namespace detail

}  // namespace nvis
