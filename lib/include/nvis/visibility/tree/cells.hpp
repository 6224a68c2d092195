#pragma once
// Leaf cells of a visibility structure: the tree's walk from each piece's
// minimal polytope, splitting by every inner node's hyperplane. The builder
// keeps the cells; a structure read from a file (serialize.hpp) has only the
// hyperplanes and labels, and rebuild_cells() recomputes the cells from them
// with the same splits.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "nvis/polytope/split.hpp"
#include "nvis/visibility/tree/bsp.hpp"

namespace nvis {

template <class K, std::size_t n>
void rebuild_cells(VisibilityStructure<K, n>& s) {
  s.cells.assign(s.nodes.size(), std::nullopt);
  std::vector<std::pair<std::uint32_t, LineCone<K, n>>> stack;
  for (std::size_t p = 0; p < s.roots.size(); ++p) stack.emplace_back(s.roots[p], s.shaft.pieces[p].cone);
  while (!stack.empty()) {
    auto [id, cell] = std::move(stack.back());
    stack.pop_back();
    const BspNode& node = s.nodes[id];
    if (node.leaf()) {
      if (node.label != Label::Empty) s.cells[id] = std::move(cell);
      continue;
    }
    auto r = split(cell, s.planes[static_cast<std::size_t>(node.plane)]);
    if (r.positive) stack.emplace_back(node.pos, std::move(*r.positive));
    if (r.negative) stack.emplace_back(node.neg, std::move(*r.negative));
  }
}

// Visit every labelled leaf of piece p that has its cell: f(node id, cell).
// A structure without cells (read from a file, or a lazy tree sealed
// without them) visits none until rebuild_cells() runs.
template <class K, std::size_t n, class F>
void for_each_leaf(const VisibilityStructure<K, n>& s, std::size_t p, F&& f) {
  for_each_leaf_below(s.nodes, s.roots[p], [&](std::uint32_t id) {
    if (s.nodes[id].label != Label::Empty && id < s.cells.size() && s.cells[id]) f(id, *s.cells[id]);
  });
}

}  // namespace nvis
