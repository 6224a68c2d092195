#pragma once
// What a constructed ray is known to lie on: the hyperplanes a cut vertex of
// a split shares with the edge it cuts, and one hyperplane it lies strictly
// inside of. A kernel that computes with widening enclosures (Filtered) can
// re-derive a tight enclosure of the ray from these input-sized hyperplanes
// instead of from its chain of constructions (null_vector.hpp,
// docs/kernels.md); the other kernels ignore it.
//
// The split builds one table per cut, shared by its new vertices: the
// enclosures of the cut cone's facets and of h, and per new vertex a row of
// indices into them.
#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "nvis/kernels/interval.hpp"

namespace nvis {

template <std::size_t D>
struct SupportTable {
  // Enclosures of positive multiples of the hyperplanes.
  std::vector<std::array<Interval, D>> planes;
  // The row of a ray, from its offset: a plane it lies strictly on the
  // positive side of (its witness), the count k of planes it lies on, then
  // their k indices. One array for all rows: one allocation per split.
  std::vector<std::uint32_t> rows;
};

template <std::size_t D>
struct Support {
  std::shared_ptr<const SupportTable<D>> table;
  std::uint32_t offset = 0;

  explicit operator bool() const { return table != nullptr; }
  std::uint32_t witness() const { return table->rows[offset]; }
  std::uint32_t count() const { return table->rows[offset + 1]; }
  const std::array<Interval, D>& plane(std::uint32_t i) const {
    return table->planes[table->rows[offset + 2 + i]];
  }
};

// Does kernel K use supports? (K::uses_support; false when absent.)
template <class K>
constexpr bool uses_support = requires {
  requires K::uses_support;
};

}  // namespace nvis
