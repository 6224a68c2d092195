#pragma once
// Interval arithmetic for the Filtered kernel: CGAL's Interval_nt, unprotected,
// so that one rounding-mode switch (RoundingGuard) covers a whole batch of
// operations instead of one switch per operation.
#include <CGAL/FPU.h>
#include <CGAL/Interval_nt.h>

#include "nvis/kernels/sign.hpp"

namespace nvis {

using Interval = CGAL::Interval_nt<false>;
using RoundingGuard = CGAL::Protect_FPU_rounding<true>;

// The certain sign of an interval, or nothing when it contains zero and the
// interval is not the point zero.
struct IntervalSign {
  bool certain;
  Sign sign;
};

inline IntervalSign interval_sign(const Interval& x) {
  if (x.inf() > 0) return {true, Sign::Positive};
  if (x.sup() < 0) return {true, Sign::Negative};
  if (x.inf() == 0 && x.sup() == 0) return {true, Sign::Zero};
  return {false, Sign::Zero};
}

}  // namespace nvis
