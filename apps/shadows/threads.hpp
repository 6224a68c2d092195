#pragma once
// How many threads a run uses: the requested count, or every hardware
// thread when none was requested (0). TBB runs the work in an arena of
// that many.
#include <algorithm>
#include <thread>

namespace nvis::shadows {

inline int thread_count(int requested) {
  if (requested > 0) return requested;
  return std::max(1, int(std::thread::hardware_concurrency()));
}

}  // namespace nvis::shadows
