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
#include "nvis_fuzz/visibility_case.hpp"

namespace nvis::fuzz {

// kDoublePolytopes adds Double's minimal polytopes and split chains, which
// are checked for crashes and hangs only (docs/fuzzing.md: Double can loop in
// minimal_polytope, so the ctest run leaves it out until that is fixed).
// kVisibility (scenes with occluders) has its own ctest run and
// time budget, so it is not in kCertified.
enum Family : unsigned {
  kPredicates = 1,
  kVecOps = 2,
  kFaces = 4,
  kPolytopes = 8,
  kDoublePolytopes = 16,
  kCertified = 15,
  kVisibility = 32
};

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

// `Compiled` is the set of families instantiated at all: each libFuzzer
// target compiles only its own (a target with every family took over 20
// minutes to build under the sanitizers on the shared machine); the seeded
// driver compiles them all and picks at run time.
inline constexpr unsigned kAllFamilies = kCertified | kDoublePolytopes | kVisibility;

template <std::size_t n, unsigned Compiled>
void run_case(Source& src, Report& rep, unsigned families, const SceneSettings& vis) {
  families &= Compiled;
  const Pool<n> pool = random_pool<n>(src);
  if constexpr ((Compiled & kPredicates) != 0)
    if (families & kPredicates) {
      check_orientation<n>(src, rep, pool);
      check_side<n>(src, rep, pool);
    }
  if constexpr ((Compiled & kVecOps) != 0)
    if (families & kVecOps) {
      check_vec_plan<n>(src, rep, pool);
      check_decomposable<n>(src, rep, pool);
      check_apply<n>(src, rep, pool);
    }
  if constexpr ((Compiled & kFaces) != 0)
    if (families & kFaces) {
      FaceInput<n> in;
      FaceOutcome<n> out;
      check_face<n>(src, rep, pool, in, out);
      if (out.face) check_stabs<n>(src, rep, pool, in, *out.face);
    }
  if constexpr ((Compiled & (kPolytopes | kDoublePolytopes)) != 0)
    if (families & (kPolytopes | kDoublePolytopes))
      check_polytopes<n>(src, rep, pool, families & kDoublePolytopes);
  if constexpr ((Compiled & kVisibility) != 0)
    if (families & kVisibility) check_visibility<n>(src, rep, pool, vis);
}

template <unsigned Compiled = kAllFamilies>
void run_case(std::size_t n, Source& src, Report& rep, unsigned families, const SceneSettings& vis = {}) {
  switch (n) {
    case 2:
      return run_case<2, Compiled>(src, rep, families, vis);
    case 3:
      return run_case<3, Compiled>(src, rep, families, vis);
    case 4:
      return run_case<4, Compiled>(src, rep, families, vis);
    default:
      return run_case<5, Compiled>(src, rep, families, vis);
  }
}

}  // namespace nvis::fuzz
