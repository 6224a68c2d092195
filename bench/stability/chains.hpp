#pragma once
// Split chains of the stability sweep: a chain recorded with Filtered is
// replayed by a kernel; every intermediate polytope (both parts of every
// split) goes through nvis::validate with that kernel's own predicates
// (valid_cone), and
// the followed part is compared with Exact's replay (same vertices, facets,
// incidences and edges). An nvis::Error (or any exception) from a floating
// kernel ends the chain as failed. A floating kernel's chain whose polytope
// outgrows Exact's (diverged) is stopped there: its combinatorics already
// differ, and validating a polytope of thousands of vertices per step (the
// edge check is quadratic) would take the sweep hours in n = 4 and 5.
#include <algorithm>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <optional>
#include <string>
#include <vector>

#include "nvis/testing/nonminimal_polytope.hpp"
#include "nvis/testing/validate.hpp"
#include "stability/polytope_inputs.hpp"

namespace nvis::stab {

inline constexpr std::size_t never = SIZE_MAX;

struct ChainOutcome {
  std::size_t failed_at = never;            // first step with an invalid polytope or an error
  std::size_t mismatch_at = never;          // first step whose combinatorics differ from Exact's
  std::size_t stopped_at = never;           // step at which a diverged chain was stopped
  std::vector<double> split_ns;             // time of each split
  std::vector<std::size_t> split_vertices;  // vertex count of each polytope split
};

template <class A, class B>
bool same_combinatorics(const A& a, const B& b) {
  return a.num_vertices() == b.num_vertices() && a.num_facets() == b.num_facets() &&
         a.incidence() == b.incidence() && a.edges() == b.edges();
}

// Certified kernels must pass the whole validator. A floating kernel's cut
// vertex is (h.r1) r2 - (h.r2) r1 rounded, so h . v is almost never exactly
// 0 and "vertex is not on facet" would fail every chain at its first split;
// for them the structure is judged instead: every other check of the
// validator (non-incident vertices strictly inside, at least D-1 facets per
// vertex and vertices per facet, edges equal to the adjacency test's) and,
// for D <= 6, Euler-Poincare and the diamond property of the derived
// lattice.
template <std::size_t D, class K>
bool valid_cone(const Cone<D, K>& c) {
  if (K::certified) return validate(c, D <= 6).ok();
  ValidationReport r = validate(c, false);
  for (const auto& p : r.problems)
    if (p.find("is not on facet") == std::string::npos) return false;
  if (D > 6) return true;
  ValidationReport lattice;
  detail::check_lattice(face_lattice(c), D - 1, lattice);
  return lattice.ok();
}

template <std::size_t D, class K>
bool valid_parts(const SplitResult<D, K>& r) {
  for (const auto* part : {&r.positive, &r.negative})
    if (*part && !valid_cone(**part)) return false;
  return true;
}

// Where a chain starts: the minimal polytope of the faces (Theorem 4), or
// the non-minimal one of earlier work (the Theorem 3 half-spaces cut out of
// a bounding simplex, nonminimal_polytope.hpp), which holds it; the same
// splits follow on both.
enum class Start { Minimal, NonMinimal };

template <class K, std::size_t n>
LineCone<K, n> start_cone(const bench::FacePoints<n>& f, Start start) {
  if (start == Start::Minimal) return bench::minimal_cone<K, n>(f);
  return nonminimal_polytope<K, n>(make_face<K, n>(f.a), make_face<K, n>(f.b)).front();
}

// Exact's replay: the followed polytope after each step (ref[0] is the
// start); shorter than the chain if both parts of a split were empty, or if
// a part passed `max_size` vertices, which sets `capped` (the chain is
// then replayed only that far: the splits were drawn to keep the minimal
// start's parts small, and from the non-minimal start they need not).
template <std::size_t n>
std::vector<LineCone<Exact, n>> exact_replay(const bench::FacePoints<n>& faces,
                                             const bench::ChainSpec<n>& spec, Start start = Start::Minimal,
                                             std::size_t max_size = SIZE_MAX, bool* capped = nullptr) {
  std::vector<LineCone<Exact, n>> ref{start_cone<Exact, n>(faces, start)};
  for (const auto& s : spec) {
    auto next = bench::follow(split(ref.back(), flat_vec<Exact, n>(s.flat, 1)), s.side);
    if (!next) break;
    if (next->num_vertices() > max_size) {
      if (capped != nullptr) *capped = true;
      break;
    }
    ref.push_back(std::move(*next));
  }
  return ref;
}

// The most vertices a floating kernel's part may have at `step` before its
// chain counts as diverged: four times Exact's polytopes there, and at least
// four times the chain's vertex cap.
template <std::size_t n>
std::size_t diverged_size(const std::vector<LineCone<Exact, n>>& ref, std::size_t step) {
  std::size_t m = bench::max_vertices();
  for (std::size_t i : {step - 1, step})
    if (i < ref.size()) m = std::max(m, ref[i].num_vertices());
  return 4 * m;
}

template <std::size_t D, class K>
bool outgrows(const SplitResult<D, K>& r, std::size_t limit) {
  for (const auto* part : {&r.positive, &r.negative})
    if (*part && (*part)->num_vertices() > limit) return true;
  return false;
}

template <class K, std::size_t n>
void replay_steps(const bench::FacePoints<n>& faces, const bench::ChainSpec<n>& spec,
                  const std::vector<LineCone<Exact, n>>& ref, Start start, ChainOutcome& out,
                  std::size_t& step) {
  using Clock = std::chrono::steady_clock;
  std::optional<LineCone<K, n>> cur = start_cone<K, n>(faces, start);
  if (!valid_cone(*cur)) out.failed_at = 0;
  if (!same_combinatorics(*cur, ref[0])) out.mismatch_at = 0;
  for (step = 1; step <= spec.size(); ++step) {
    const auto h = flat_vec<K, n>(spec[step - 1].flat, 1);
    out.split_vertices.push_back(cur->num_vertices());
    const auto t0 = Clock::now();
    auto parts = split(*cur, h);
    out.split_ns.push_back(std::chrono::duration<double, std::nano>(Clock::now() - t0).count());
    if (!K::certified && outgrows(parts, diverged_size<n>(ref, step))) {
      out.stopped_at = step;
      out.mismatch_at = std::min(out.mismatch_at, step);
      break;
    }
    if (out.failed_at == never && !valid_parts(parts)) out.failed_at = step;
    cur = bench::follow(std::move(parts), spec[step - 1].side);
    const bool ref_has = step < ref.size();
    if (out.mismatch_at == never && (!cur || !ref_has || !same_combinatorics(*cur, ref[step])))
      out.mismatch_at = step;
    if (!cur) break;
  }
}

template <class K, std::size_t n>
ChainOutcome replay_checked(const bench::FacePoints<n>& faces, const bench::ChainSpec<n>& spec,
                            const std::vector<LineCone<Exact, n>>& ref, Start start = Start::Minimal) {
  ChainOutcome out;
  std::size_t step = 0;
  try {
    replay_steps<K, n>(faces, spec, ref, start, out, step);
  } catch (const std::exception&) {
    if (out.failed_at == never) out.failed_at = step;
    if (out.mismatch_at == never) out.mismatch_at = step;
  }
  return out;
}

}  // namespace nvis::stab
