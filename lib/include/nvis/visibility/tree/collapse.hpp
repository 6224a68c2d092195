#pragma once
// The tree of a visibility structure without the nodes that decide
// nothing: an inner node whose leaves below all carry one label becomes a
// leaf with that label. The builder inserts each occluder into every cell
// it cuts, so a region that a mesh hides is cut by every edge of the mesh
// before each piece is labelled occluded; the query for a point then
// splits its region at each of those nodes for nothing (the exact render's
// cost, docs/shadows.md). Labels of real lines are kept: an empty leaf
// holds no real line (grassmann.hpp), so it joins either label, and a
// pending leaf (lazy.hpp) joins none. The nodes and planes left are
// renumbered in the builder's order (children after their parent), and a
// merged leaf has no cell (rebuild_cells() recomputes it).
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "nvis/visibility/tree/bsp.hpp"

namespace nvis {

namespace detail {

// A subtree's one label, or none when it holds two (or a pending leaf).
enum class Uniform : std::uint8_t { Any, Visible, Occluded, Mixed };

inline Uniform join(Uniform a, Uniform b) {
  if (a == Uniform::Any) return b;
  if (b == Uniform::Any || a == b) return a;
  return Uniform::Mixed;
}

template <class K, std::size_t n>
class Collapser {
 public:
  explicit Collapser(VisibilityStructure<K, n>& s) : s_(s), uniform_(s.nodes.size(), Uniform::Mixed) {}

  void run() {
    for (const std::uint32_t root : s_.roots) label(root);
    std::vector<std::uint32_t> roots;
    for (const std::uint32_t root : s_.roots) roots.push_back(copy(root));
    s_.roots = std::move(roots);
    s_.nodes = std::move(nodes_);
    s_.cells = std::move(cells_);
    s_.planes = std::move(planes_);
    s_.sources = std::move(sources_);
    s_.copies = std::move(copies_);
    if (!s_.pending.empty()) s_.pending = std::move(pending_);
    count_nodes(s_);
  }

 private:
  // Post-order, on an explicit stack: trees can be thousands of nodes deep.
  void label(std::uint32_t root) {
    std::vector<std::pair<std::uint32_t, bool>> stack{{root, false}};
    while (!stack.empty()) {
      const auto [id, children_done] = stack.back();
      stack.pop_back();
      const BspNode& node = s_.nodes[id];
      if (node.leaf()) {
        uniform_[id] = leaf_label(id);
      } else if (children_done) {
        uniform_[id] = join(uniform_[node.pos], uniform_[node.neg]);
      } else {
        stack.push_back({id, true});
        stack.push_back({node.pos, false});
        stack.push_back({node.neg, false});
      }
    }
  }

  Uniform leaf_label(std::uint32_t id) const {
    if (s_.is_pending(id)) return Uniform::Mixed;
    switch (s_.nodes[id].label) {
      case Label::Visible:
        return Uniform::Visible;
      case Label::Occluded:
        return Uniform::Occluded;
      case Label::Empty:
        return Uniform::Any;
    }
    return Uniform::Mixed;
  }

  // Copies the subtree at `id` into the new arrays, preorder; returns its new id.
  std::uint32_t copy(std::uint32_t id) {
    const std::uint32_t out = static_cast<std::uint32_t>(nodes_.size());
    const BspNode node = s_.nodes[id];
    const Uniform u = uniform_[id];
    nodes_.push_back(node);
    cells_.emplace_back();
    pending_.push_back(s_.is_pending(id) ? s_.pending[id] : no_pending);
    if (node.leaf() || u != Uniform::Mixed) {
      BspNode& leaf = nodes_[out];
      leaf.plane = -1;
      leaf.pos = leaf.neg = 0;
      if (!node.leaf())
        leaf.label = u == Uniform::Visible    ? Label::Visible
                     : u == Uniform::Occluded ? Label::Occluded
                                              : Label::Empty;
      if (node.leaf() && id < s_.cells.size()) cells_[out] = std::move(s_.cells[id]);
      return out;
    }
    nodes_[out].plane = plane(static_cast<std::size_t>(node.plane));
    const std::uint32_t pos = copy(node.pos);
    const std::uint32_t neg = copy(node.neg);
    nodes_[out].pos = pos;
    nodes_[out].neg = neg;
    return out;
  }

  std::int32_t plane(std::size_t old) {
    if (plane_map_.empty()) plane_map_.assign(s_.planes.size(), -1);
    if (plane_map_[old] < 0) {
      plane_map_[old] = static_cast<std::int32_t>(planes_.size());
      planes_.push_back(s_.planes[old]);
      sources_.push_back(s_.sources[old]);
      if (old < s_.copies.size()) copies_.push_back(std::move(s_.copies[old]));
    }
    return plane_map_[old];
  }

  VisibilityStructure<K, n>& s_;
  std::vector<Uniform> uniform_;
  std::vector<BspNode> nodes_;
  std::vector<std::optional<LineCone<K, n>>> cells_;
  std::vector<std::uint32_t> pending_;
  std::vector<LineVec<K, n>> planes_;
  std::vector<PlaneSource> sources_;
  std::vector<std::vector<PlaneSource>> copies_;
  std::vector<std::int32_t> plane_map_;
};

}  // namespace detail

template <class K, std::size_t n>
void collapse_uniform_subtrees(VisibilityStructure<K, n>& s) {
  detail::Collapser<K, n>(s).run();
}

}  // namespace nvis
