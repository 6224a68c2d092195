#pragma once
// The one set of checks both drivers run. A case draws a pool of points and
// then runs the chosen families of checks on it; the seeded driver runs all
// families, each libFuzzer target one.
#include <cstddef>

#include "nvis_fuzz/check_minimal_polytope.hpp"
#include "nvis_fuzz/check_predicates.hpp"
#include "nvis_fuzz/check_split.hpp"
#include "nvis_fuzz/check_stabs.hpp"
#include "nvis_fuzz/check_vec_ops.hpp"

namespace nvis::fuzz {

// kDoublePolytopes adds Double's minimal polytopes and split chains, which
// are checked for crashes and hangs only (docs/fuzzing.md: Double can loop in
// minimal_polytope, so the ctest run leaves it out until that is fixed).
enum Family : unsigned { kPredicates = 1, kVecOps = 2, kFaces = 4, kPolytopes = 8, kDoublePolytopes = 16, kCertified = 15 };

// A minimal polytope, then a split chain from one of its cones.
template <std::size_t n>
void check_polytopes(Source& src, Report& rep, const Pool<n>& pool, bool with_double) {
  std::optional<MinimalPolytope<Exact, n>> e;
  std::optional<MinimalPolytope<Filtered, n>> f;
  std::optional<MinimalPolytope<Double, n>> d;
  check_minimal_polytope<n>(src, rep, pool, e, f, d, with_double);
  if (!e) return;
  const auto ec = e->polytopes();
  if (ec.empty()) return;
  const std::size_t i = src.below(ec.size());
  std::optional<LineCone<Double, n>> dc;
  if (d && d->polytopes().size() == ec.size()) dc = d->polytopes()[i];
  check_split_chain<n>(src, rep, pool, ec[i], f->polytopes()[i], dc, "cone " + std::to_string(i));
}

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
  if (families & (kPolytopes | kDoublePolytopes)) check_polytopes<n>(src, rep, pool, families & kDoublePolytopes);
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
