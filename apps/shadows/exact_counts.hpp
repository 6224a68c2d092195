#pragma once
// What the exact method has built so far, for the results (the seed
// paper's Fig. 3 counts BSP inner nodes). With --precompute visible the
// pairs are built during the render, so the counts are read after it.
#include <cstddef>

namespace nvis::shadows {

struct ExactCounts {
  std::size_t pairs = 0;        // lights x receivers
  std::size_t built = 0;        // pairs decided (built, or adopted from the cache)
  std::size_t structures = 0;   // pairs that needed a BSP (some occluder candidate)
  std::size_t inner_nodes = 0;  // BSP inner nodes over all built pairs
  double build_seconds = 0;     // summed over threads, the cache's pairs excluded
};

class ExactCounter {
 public:
  virtual ~ExactCounter() = default;
  virtual ExactCounts counts() const = 0;
};

}  // namespace nvis::shadows
