#pragma once
// The visibility structure of faces A and B among occluders (Sect. 5.1): a
// BSP tree of the line space per shaft piece, whose inner nodes are
// hyperplanes dual to (n-2)-flats bounding the clipped occluders
// (blocker.hpp) and whose leaves are convex cells labelled visible,
// occluded, or empty (proven to hold no real line, grassmann.hpp). The
// visible leaves are P_AB - U P_ABOi. A node's hyperplane is planes[plane];
// sources[plane] says which occluder flat it is dual to, so a stored tree can
// be rebuilt from the input faces (serialize.hpp).
//
// A tree may be unfinished (lazy.hpp): a visible leaf that still has
// blockers to take is pending, pending[id] the index of its next blocker in
// blockers[piece]. Its label is visible only for the blockers before that;
// the from-point query (region.hpp) takes the rest itself.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "nvis/visibility/shaft/blocker.hpp"
#include "nvis/visibility/shaft/shaft.hpp"

namespace nvis {

enum class Label : std::uint8_t { Visible = 0, Occluded = 1, Empty = 2 };

struct BspNode {
  std::int32_t plane = -1;  // -1 for a leaf
  std::uint32_t pos = 0, neg = 0;
  Label label = Label::Visible;
  bool leaf() const { return plane < 0; }
};

// f(id) for every leaf below `root`, positive sides first, without
// recursion (trees of long insertion chains are deep).
template <class F>
void for_each_leaf_below(const std::vector<BspNode>& nodes, std::uint32_t root, F&& f) {
  std::vector<std::uint32_t> stack{root};
  while (!stack.empty()) {
    const std::uint32_t id = stack.back();
    stack.pop_back();
    const BspNode& node = nodes[id];
    if (node.leaf()) {
      f(id);
      continue;
    }
    stack.push_back(node.neg);
    stack.push_back(node.pos);
  }
}

struct PlaneSource {
  std::uint32_t piece = 0, occluder = 0, flat = 0;
};

// What the builder may leave out; every option off gives the plain
// construction, for the node counts of docs/visibility.md.
struct BuildOptions {
  bool cull = true;        // drop occluders whose O' is empty or misses the piece
  bool skip_uncut = true;  // insert no hyperplane into a cell it does not cut
  bool prune = true;       // stop at cells proven to hold no real line
  bool order = true;       // insert the occluders blocking most of the shaft first (occluder_order.hpp)
  bool nearest_a = false;  // with order: those nearest A first instead (front to back from a light)
};

struct BuildStats {
  std::size_t culled_empty = 0;  // (piece, occluder) pairs with empty O'
  std::size_t culled_shaft = 0;  // ... whose blocked set misses the piece's cone
  std::size_t inner_nodes = 0, leaves = 0;
  std::size_t visible_leaves = 0, occluded_leaves = 0, empty_leaves = 0;
  std::size_t pending_leaves = 0;  // visible leaves with blockers still to take
};

// pending[id] of a leaf that takes no more blockers.
inline constexpr std::uint32_t no_pending = UINT32_MAX;

template <class K, std::size_t n>
struct VisibilityStructure {
  // The input, kept for serialization.
  std::vector<Point<n>> a_points, b_points;
  std::vector<std::vector<Point<n>>> occluder_points;

  Shaft<K, n> shaft;
  std::vector<Face<n>> occluders;
  std::vector<std::uint32_t> roots;  // one per shaft piece
  std::vector<BspNode> nodes;
  std::vector<LineVec<K, n>> planes;
  std::vector<PlaneSource> sources;
  // By plane: every flat of the blockers resolved so far that is this
  // hyperplane (collinear edges of neighbouring faces, sources[i] among
  // them); the region filter reads the points they pass through. Empty
  // after reading a file.
  std::vector<std::vector<PlaneSource>> copies;
  // The cell of every leaf (by node index); absent after loading, or after
  // a lazy tree is sealed without keep_cells (lazy.hpp), until
  // rebuild_cells() runs.
  std::vector<std::optional<LineCone<K, n>>> cells;
  // By node: the next blocker of a pending leaf, else no_pending; empty
  // when no leaf is pending. The blockers of each piece, in the order the
  // builder takes them, are kept while some leaf is pending.
  std::vector<std::uint32_t> pending;
  std::vector<std::vector<AdmittedBlocker<K, n>>> blockers;
  BuildOptions options;
  BuildStats stats;

  bool is_pending(std::uint32_t id) const { return id < pending.size() && pending[id] != no_pending; }
};

template <class K, std::size_t n>
void count_nodes(VisibilityStructure<K, n>& s) {
  BuildStats& st = s.stats;
  st.inner_nodes = st.leaves = st.visible_leaves = st.occluded_leaves = st.empty_leaves = st.pending_leaves =
      0;
  for (std::uint32_t id = 0; id < s.nodes.size(); ++id) {
    const BspNode& node = s.nodes[id];
    if (!node.leaf()) {
      ++st.inner_nodes;
      continue;
    }
    ++st.leaves;
    if (s.is_pending(id)) ++st.pending_leaves;
    if (node.label == Label::Visible) ++st.visible_leaves;
    if (node.label == Label::Occluded) ++st.occluded_leaves;
    if (node.label == Label::Empty) ++st.empty_leaves;
  }
}

}  // namespace nvis
