#pragma once
// The one set of checks both drivers run. A case draws a pool of points and
// then runs the chosen families of checks on it; the seeded driver runs all
// families, each libFuzzer target one.
#include <cstddef>

#include "nvis_fuzz/check_predicates.hpp"
#include "nvis_fuzz/check_stabs.hpp"
#include "nvis_fuzz/check_vec_ops.hpp"

namespace nvis::fuzz {

enum Family : unsigned { kPredicates = 1, kVecOps = 2, kFaces = 4, kAll = 7 };

template <std::size_t n>
void run_case(Source& src, Report& rep, unsigned families) {
  const Pool<n> pool = random_pool<n>(src);
  if (families & kPredicates) {
    check_orientation<n>(src, rep, pool);
    check_side<n>(src, rep, pool);
  }
  if (families & kVecOps) {
    check_vec_plan<n>(src, rep, pool);
    check_decomposable<n>(src, rep, pool);
    check_apply<n>(src, rep, pool);
  }
  if (families & kFaces) {
    FaceInput<n> in;
    FaceOutcome<n> out;
    check_face<n>(src, rep, pool, in, out);
    if (out.face) check_stabs<n>(src, rep, pool, in, *out.face);
  }
}

inline void run_case(std::size_t n, Source& src, Report& rep, unsigned families) {
  switch (n) {
    case 2: return run_case<2>(src, rep, families);
    case 3: return run_case<3>(src, rep, families);
    case 4: return run_case<4>(src, rep, families);
    default: return run_case<5>(src, rep, families);
  }
}

}  // namespace nvis::fuzz
