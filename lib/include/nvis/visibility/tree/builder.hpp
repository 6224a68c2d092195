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
// once per piece (plane_table.hpp), and a cell below a node on it knows
// its side. Which planes are one is settled blocker by blocker, in the
// blockers' order (DistinctPlanes), and a class is stored as its first
// member, so neither the tree nor its plane vectors depend on the order in
// which leaves are visited: a lazy tree (lazy.hpp) is a part of the whole.
#include <cstddef>
#include <cstdint>
#include <deque>
#include <optional>
#include <tuple>
#include <vector>

#include "nvis/kernels/budget.hpp"
#include "nvis/polytope/split.hpp"
#include "nvis/visibility/shaft/admit.hpp"
#include "nvis/visibility/tree/bsp.hpp"
#include "nvis/visibility/tree/cell_sides.hpp"
#include "nvis/visibility/tree/plane_table.hpp"
#include "nvis/visibility/witness/grassmann.hpp"

namespace nvis {

namespace detail {

template <class K, std::size_t n>
class BspBuilder {
 public:
  using Cell = LineCone<K, n>;
  using Admitted = AdmittedBlocker<K, n>;
  static constexpr std::uint32_t none = UINT32_MAX;
  explicit BspBuilder(VisibilityStructure<K, n>& s) : s_(s) {}

  // The root of every piece, pending on its first blocker. `given[p]`,
  // when present, is admitted_blockers(s, p, s.stats), already computed (and
  // counted) by the caller.
  void start(std::vector<std::vector<Admitted>> given) {
    for (std::uint32_t p = 0; p < s_.shaft.pieces.size(); ++p) {
      s_.blockers.push_back(p < given.size() ? std::move(given[p])
                                             : admitted_blockers<K, n>(s_, p, s_.stats));
      classes_.emplace_back();
      piece_ = p;
      const std::uint32_t root = add_leaf(s_.shaft.pieces[p].cone, none);
      s_.roots.push_back(root);
      if (s_.nodes[root].label == Label::Visible && !s_.blockers[p].empty()) s_.pending[root] = 0;
    }
  }

  // Depth-first: a leaf takes the blockers in order and each visible part
  // of it goes on to the next, so a leaf is done (occluded, or visible after
  // the last blocker) long before the tree is. `done(p, id)` is told each
  // done leaf; when it returns true the build stops there, with the tree
  // unfinished (its leaves still pending), and build returns false.
  template <class Done>
  bool build(std::vector<std::vector<Admitted>> given, Done&& done) {
    start(std::move(given));
    bool finished = true;
    for (std::uint32_t p = 0; p < s_.roots.size() && finished; ++p) finished = finish_piece(p, done);
    if (finished) {
      s_.pending.clear();
      s_.blockers.clear();
    }
    count_nodes(s_);
    return finished;
  }

  // Inserts the next blocker of pending leaf `leaf`: it becomes an inner
  // node, or occluded, or stays visible; every visible leaf it leaves
  // (visible(), in order) is pending on the blocker after, if any. The
  // same insertions in any order of leaves give the same tree, so a lazy
  // tree (lazy.hpp) grows into the one build() makes.
  void advance(std::uint32_t leaf) {
    charge_budget();  // budget.hpp: one insertion (its splits are charged too)
    const std::uint32_t p = node_piece_[leaf], k = s_.pending[leaf];
    s_.pending[leaf] = no_pending;
    const std::size_t first = s_.nodes.size();
    select(p, s_.blockers[p][k], resolved(p, k));
    insert(leaf);
    const std::uint32_t next = k + 1 < s_.blockers[p].size() ? k + 1 : no_pending;
    for (const std::uint32_t v : visible_) s_.pending[v] = next;
    if (drop_done_cells_) drop_done(leaf, first);
  }

  const std::vector<std::uint32_t>& visible() const { return visible_; }

  // Whether advance() frees the cells of the leaves it leaves done, which
  // no later insertion needs (a renderer keeps only planes and labels).
  void drop_done_cells(bool on) { drop_done_cells_ = on; }

 private:
  // Builds piece p's tree to its done leaves, depth-first (build()).
  template <class Done>
  bool finish_piece(std::uint32_t p, Done& done) {
    std::vector<std::uint32_t> waiting;
    if (s_.nodes[s_.roots[p]].label == Label::Visible) waiting.push_back(s_.roots[p]);
    const auto occluded = [this](std::size_t id) {
      return s_.nodes[id].leaf() && s_.nodes[id].label == Label::Occluded;
    };
    while (!waiting.empty()) {
      const std::uint32_t leaf = waiting.back();
      waiting.pop_back();
      if (!s_.is_pending(leaf)) {
        if (done(p, leaf)) return false;
        continue;
      }
      const std::size_t first = s_.nodes.size();
      advance(leaf);
      if (occluded(leaf) && done(p, leaf)) return false;
      for (std::size_t id = first; id < s_.nodes.size(); ++id)
        if (occluded(id) && done(p, std::uint32_t(id))) return false;
      for (auto it = visible_.rbegin(); it != visible_.rend(); ++it) waiting.push_back(*it);
    }
    return true;
  }

  // The classes of blocker k's planes among piece p's planes so far.
  // Blockers are resolved in their order, each when a leaf first reaches
  // it, so every walk (the whole build's, a lazy tree's) finds the same
  // classes with the same first members, and blockers that no leaf reaches
  // (all occluded before) cost no exact plane key.
  const std::vector<SamePlane>& resolved(std::uint32_t p, std::size_t k) {
    PieceClasses& c = classes_[p];
    while (c.refs.size() <= k) {
      const std::uint32_t b = std::uint32_t(c.refs.size());
      c.refs.emplace_back();
      const Admitted& a = s_.blockers[p][b];
      for (std::uint32_t j = 0; j < a.blocker.planes.size(); ++j) {
        c.refs.back().push_back(c.distinct.resolve(a.blocker.planes[j], flat_of(a, j)));
        if (c.distinct.size() > c.stored.size()) c.stored.push_back({-1, b, j, {}});
        add_copy(c.stored[c.refs.back().back().index], {p, a.occluder, a.blocker.ids[j]});
      }
    }
    return c.refs[k];
  }

  // The cells of the leaves that advance() left done: `leaf` and the nodes
  // from `first` on.
  void drop_done(std::uint32_t leaf, std::size_t first) {
    const auto release = [this](std::size_t id) {
      if (s_.nodes[id].leaf() && !s_.is_pending(std::uint32_t(id))) s_.cells[id].reset();
    };
    release(leaf);
    for (std::size_t id = first; id < s_.nodes.size(); ++id) release(id);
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
    stored_ = &classes_[p].stored;
    visible_.clear();
  }

  // Where the class of the current blocker's plane k is stored in s_.planes
  // (nullopt before its first node), with the sign of plane k against it
  // (the stored plane is the class's first member).
  std::optional<SamePlane> stored(std::size_t k) const {
    const SamePlane& r = (*refs_)[k];
    const Stored& at = (*stored_)[r.index];
    if (at.index < 0) return std::nullopt;
    return SamePlane{std::uint32_t(at.index), r.sign};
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

  // The hyperplane that the blocker's plane k is stored as (its class's
  // first member, stored or not yet), and whether that has the opposite
  // orientation.
  const LineVec<K, n>& plane_vec(std::size_t k) const {
    const Stored& at = (*stored_)[(*refs_)[k].index];
    return s_.blockers[piece_][at.blocker].blocker.planes[at.plane];
  }
  bool flipped(std::size_t k) const { return (*refs_)[k].sign < 0; }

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
    s_.pending.push_back(no_pending);
    parent_.push_back(parent);
    node_piece_.push_back(piece_);
    return id;
  }

  // Stores plane k's class at its first node, as the class's first member
  // (which does not depend on the walk, so neither does the stored vector).
  std::int32_t plane_index(std::size_t k) {
    Stored& at = (*stored_)[(*refs_)[k].index];
    if (at.index < 0) {
      const Admitted& first = s_.blockers[piece_][at.blocker];
      at.index = static_cast<std::int32_t>(s_.planes.size());
      s_.planes.push_back(first.blocker.planes[at.plane]);
      s_.sources.push_back({piece_, first.occluder, first.blocker.ids[at.plane]});
      s_.copies.push_back(std::move(at.copies));
    }
    return at.index;
  }

  // A class of equal planes of one piece: its index in s_.planes (-1 before
  // its first node), its first member, plane `plane` of blocker `blocker`,
  // and its members' flats until it is stored.
  struct Stored {
    std::int32_t index = -1;
    std::uint32_t blocker = 0, plane = 0;
    std::vector<PlaneSource> copies;
  };

  // The flats that are one stored plane (bsp.hpp's copies), as their
  // blockers are resolved: held by the class until it is stored.
  void add_copy(Stored& at, const PlaneSource& src) {
    if (at.index < 0)
      at.copies.push_back(src);
    else
      s_.copies[std::size_t(at.index)].push_back(src);
  }

  // A piece's classes of planes (resolved()): the deque's elements stay
  // put (select() keeps a pointer to one) while later ones are added.
  struct PieceClasses {
    DistinctPlanes<K, n> distinct;
    std::vector<Stored> stored;
    std::deque<std::vector<SamePlane>> refs;
  };

  VisibilityStructure<K, n>& s_;
  const Blocker<K, n>* blocker_ = nullptr;
  const std::vector<SamePlane>* refs_ = nullptr;  // the current blocker's planes' classes
  std::vector<Stored>* stored_ = nullptr;         // ... of its piece
  std::vector<std::uint32_t> parent_;             // by node id
  std::vector<std::uint32_t> node_piece_;         // by node id
  std::deque<PieceClasses> classes_;              // by piece
  std::uint32_t piece_ = 0, occluder_ = 0;
  bool drop_done_cells_ = false;
  std::vector<std::uint32_t> visible_;
};

}  // namespace detail

}  // namespace nvis
