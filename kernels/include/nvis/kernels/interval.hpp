#pragma once
// Interval arithmetic for the Filtered kernel: CGAL's Interval_nt, unprotected,
// so that one rounding-mode switch (RoundingGuard) covers a whole batch of
// operations instead of one switch per operation.
#include <CGAL/FPU.h>
#include <CGAL/Interval_nt.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>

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

// Rescale by a power of two so that the largest magnitude is about 1;
// exact for intervals (barring underflow, which interval arithmetic keeps
// correct) and harmless for a ray, whose positive multiples are one point of
// the oriented projective space. Without it a chain of constructions
// (combine) overflows.
template <std::size_t D>
std::array<Interval, D> normalized(std::array<Interval, D> v) {
  double m = 0;
  // Plain comparisons, not std::fmax (a libm call per element, 3.7 % of a
  // Filtered split at n = 5); a NaN end is skipped as fmax would.
  for (const auto& x : v)
    for (const double e : {std::fabs(x.inf()), std::fabs(x.sup())})
      if (e > m) m = e;
  if (!(m > 0) || !std::isfinite(m)) return v;
  int e = 0;
  std::frexp(m, &e);
  // 2^-e itself overflows when m is subnormal: scale in finite steps.
  while (e != 0) {
    const int step = std::clamp(-e, -1000, 1000);
    const double s = std::ldexp(1.0, step);
    for (auto& x : v) x = x * s;
    e += step;
  }
  return v;
}

}  // namespace nvis
