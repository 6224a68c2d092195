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

// Round to nearest again, for plain double code (a builder step) called
// from under a RoundingGuard; the mode before is restored on leaving.
struct NearestGuard {
  CGAL::Protect_FPU_rounding<true> guard{CGAL_FE_TONEAREST};
};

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

// x s for a power of two s > 0, rounded outward: exact unless the product
// leaves the normal range. Under a RoundingGuard (rounding upward), where
// -((-a) s) is a s rounded down; IA_opacify keeps the compiler from
// rewriting (-a) s as -(a s), as in CGAL's own products. One product per
// end, where CGAL's interval-by-interval product takes four.
inline Interval scaled(const Interval& x, double s) {
  return Interval(-(CGAL::IA_opacify(-x.inf()) * s), x.sup() * s);
}

// p x for an interval p with 0 < p.inf() and p.sup() finite, the same
// interval as CGAL's p * x in two products instead of four: the sign of
// each end of x picks the end of p it meets. Under a RoundingGuard. For the
// combine (h.r1) r2 - (h.r2) r1 of a cut edge, where h.r1 > 0 > h.r2
// (filtered.hpp): its products were a third of a Filtered split at n = 4.
inline Interval times_positive(const Interval& p, const Interval& x) {
  const double lo = x.inf() >= 0 ? p.inf() : p.sup();
  const double hi = x.sup() >= 0 ? p.sup() : p.inf();
  return Interval(-(CGAL::IA_opacify(-x.inf()) * lo), x.sup() * hi);
}

// Are both ends of every interval finite?
template <std::size_t D>
bool all_finite(const std::array<Interval, D>& v) {
  for (const auto& x : v)
    if (!std::isfinite(x.inf()) || !std::isfinite(x.sup())) return false;
  return true;
}

// Rescale by a power of two so that the largest magnitude is about 1
// (when it is far from 1);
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
  // Inside [2^-16, 2^16] a vector is left as it is: a combine of vectors
  // there stays below 2^49 D, far inside the double range, and most cut
  // vertices land there (rescaling them was a tenth of the first Filtered
  // split at n = 5). Scaling by a power of two changes no sign.
  if (!(m > 0) || !std::isfinite(m) || (m >= 0x1p-16 && m <= 0x1p16)) return v;
  int e = 0;
  std::frexp(m, &e);
  // 2^-e itself overflows when m is subnormal: scale in finite steps.
  while (e != 0) {
    const int step = std::clamp(-e, -1000, 1000);
    const double s = std::ldexp(1.0, step);
    for (auto& x : v) x = scaled(x, s);
    e += step;
  }
  return v;
}

}  // namespace nvis
