#pragma once
// What a constructed ray is known to lie on: the hyperplanes a cut vertex of
// a split shares with the edge it cuts, and one hyperplane it lies strictly
// inside of. A kernel that computes with widening enclosures (Filtered) can
// re-derive a tight enclosure of the ray from these input-sized hyperplanes
// instead of from its chain of constructions (null_vector.hpp,
// docs/kernels.md); the other kernels ignore it.
//
// The split builds one table per cut, shared by its new vertices: the
// enclosures of the cut cone's facets and of h, and per new vertex its
// witness and the planes it lies on as a row of bits (a list of indices
// was 17 % of a Filtered split at n = 5, where a vertex lies on ~50
// facets).
#include <array>
#include <bit>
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
  // A plane every ray of the table lies on, visited first (the split's h:
  // the common facets alone have rank D - 2), or none.
  std::uint32_t first = UINT32_MAX;
  // Per ray: a plane it lies strictly on the positive side of, and `words`
  // words of bits, bit i of word k set when it lies on plane 64 k + i.
  std::size_t words = 0;
  std::vector<std::uint32_t> witness;
  std::vector<std::uint64_t> on;
};

template <std::size_t D>
struct Support {
  std::shared_ptr<const SupportTable<D>> table;
  std::uint32_t offset = 0;  // the ray's row

  explicit operator bool() const { return table != nullptr; }
  std::uint32_t witness() const { return table->witness[offset]; }

  // f(plane) for every plane the ray lies on, the table's first one first,
  // while f returns true.
  template <class F>
  void for_each_plane(F&& f) const {
    const SupportTable<D>& t = *table;
    if (t.first != UINT32_MAX && !f(t.planes[t.first])) return;
    const std::uint64_t* row = t.on.data() + offset * t.words;
    for (std::size_t k = 0; k < t.words; ++k)
      for (std::uint64_t x = row[k]; x; x &= x - 1) {
        const std::size_t i = k * 64 + static_cast<std::size_t>(std::countr_zero(x));
        if (i != t.first && !f(t.planes[i])) return;
      }
  }
};

// Does kernel K use supports? (K::uses_support; false when absent.)
template <class K>
constexpr bool uses_support = requires {
  requires K::uses_support;
};

}  // namespace nvis
