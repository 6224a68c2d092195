#pragma once
// What a constructed ray is known to lie on: the hyperplanes a cut vertex of
// a split shares with the edge it cuts, and one hyperplane it lies strictly
// inside of. A kernel that computes with widening enclosures (Filtered) can
// re-derive a tight enclosure of the ray from these input-sized hyperplanes
// instead of from its chain of constructions (null_vector.hpp,
// docs/kernels.md); the other kernels ignore it.
//
// The split builds one table per cut, shared by its new vertices: the
// enclosures of the cut cone's facets and of h, and per new vertex (a row)
// the indices of the planes it lies on, h first.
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
  // Row r lies on planes on[start[r]] .. on[start[r + 1] - 1] and strictly
  // on the positive side of planes[witness[r]].
  std::vector<std::uint32_t> on, start, witness;
};

template <std::size_t D>
struct Support {
  std::shared_ptr<const SupportTable<D>> table;
  std::uint32_t row = 0;

  explicit operator bool() const { return table != nullptr; }
};

// Does kernel K use supports? (K::uses_support; false when absent.)
template <class K>
constexpr bool uses_support = requires { requires K::uses_support; };

}  // namespace nvis
