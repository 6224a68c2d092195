#pragma once
// The leaf of a visibility structure that holds a line: descend by the sign
// of each node's hyperplane on it. A line on a node's hyperplane or outside
// every piece has no single leaf (a measure-zero set of lines), and gets
// nullopt.
#include <cstddef>
#include <optional>

#include "nvis/visibility/tree/bsp.hpp"

namespace nvis {

template <class K, std::size_t n>
std::optional<Label> locate(const VisibilityStructure<K, n>& s, const LineVec<K, n>& line) {
  for (std::size_t p = 0; p < s.roots.size(); ++p) {
    if (!s.shaft.pieces[p].cone.contains_strictly(line)) continue;
    std::uint32_t id = s.roots[p];
    while (!s.nodes[id].leaf()) {
      const Sign t = K::sign_dot(s.planes[static_cast<std::size_t>(s.nodes[id].plane)], line);
      if (t == Sign::Zero) return std::nullopt;
      id = t == Sign::Positive ? s.nodes[id].pos : s.nodes[id].neg;
    }
    return s.nodes[id].label;
  }
  return std::nullopt;
}

}  // namespace nvis
