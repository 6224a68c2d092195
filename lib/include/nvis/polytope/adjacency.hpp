#pragma once
// The combinatorial adjacency test of the double description method: two
// extreme rays u, w of a pointed cone are adjacent (span an edge) iff no other
// extreme ray lies on every constraint hyperplane that both lie on. The
// smallest face containing u and w is cut out by exactly those hyperplanes,
// whether or not the constraint list has redundant members, so the test is
// correct for non-simple polytopes (Fukuda and Prodon 1996, Prop. 7).
#include <cstddef>
#include <cstdint>
#include <vector>

#include "nvis/polytope/index_set.hpp"

namespace nvis {

// `tight[i]`: the constraints ray i lies on; `candidates`: the rays among
// which the other ray z is sought.
inline bool adjacent(const std::vector<IndexSet>& tight, std::size_t u, std::size_t w,
                     const std::vector<std::uint32_t>& candidates, std::size_t min_common) {
  const IndexSet common = tight[u] & tight[w];
  if (common.count() < min_common) return false;
  for (std::uint32_t z : candidates)
    if (z != u && z != w && common.subset_of(tight[z])) return false;
  return true;
}

}  // namespace nvis
