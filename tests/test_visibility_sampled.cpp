// The lazy pre-pass of the `visible` query (sampled.hpp): whenever it answers,
// the full BSP answers `partial` too, both witnesses pass an exact judge that
// knows nothing of the line space, and Filtered and Exact prove the same
// witnesses; random and grid-degenerate scenes (occluders touching A or B,
// lying in their hyperplanes, sharing edges), n = 2..5. When it does not
// answer, the lazy query gives the full build's answer, with judged witnesses.
#include <catch2/catch.hpp>
#include <string>
#include <utility>

#include "nvis/instances.hpp"
#include "nvis/kernels/kernels.hpp"
#include "nvis/testing/inputs.hpp"
#include "nvis/testing/judged_scene.hpp"
#include "nvis/testing/prepass_scenes.hpp"
#include "nvis/visibility/visibility.hpp"

using namespace nvis;
using vis_test::grid_scene;
using vis_test::judge_line;
using vis_test::Pts;
using vis_test::random_scene;
using vis_test::same;
using vis_test::Scene;

namespace {

template <class K, std::size_t n>
SampledWitnesses<n> pre_pass(const Scene<n>& sc) {
  return sampled_witnesses<K, n>(sc.a, sc.b, sc.occ);
}

struct Tally {
  std::size_t scenes = 0, answered = 0, skipped = 0, undecided = 0, partial = 0;
};

// The full build's answer, or the rule it fails with.
template <class K, std::size_t n>
std::pair<std::optional<VisibilityAnswer<n>>, std::string> full_answer(const Scene<n>& sc, bool lazy) {
  try {
    return {
        lazy ? visibility<K, n>(sc.a, sc.b, sc.occ) : visibility(build_visibility<K, n>(sc.a, sc.b, sc.occ)),
        ""};
  } catch (const Error& err) {
    return {std::nullopt, err.rule()};
  }
}

// One scene: Filtered and Exact pre-passes agree exactly; an answer is
// `partial` for the full BSP (kernel K) and its witnesses are judged; the
// lazy query gives the pre-pass's answer, with judged witnesses, or else
// the BSP's. The BSP may
// fail with visibility.undecided where the pre-pass proves `partial`, or
// where the lazy query's depth-first build finds witnesses.
template <class K, std::size_t n>
void check_scene(const Scene<n>& sc, Tally& t) {
  std::optional<SampledWitnesses<n>> f, e;
  std::string rf, re;
  try {
    f = pre_pass<Filtered, n>(sc);
  } catch (const Error& err) {
    rf = err.rule();
  }
  try {
    e = pre_pass<Exact, n>(sc);
  } catch (const Error& err) {
    re = err.rule();
  }
  REQUIRE(rf == re);
  if (!f) return void(++t.skipped);
  ++t.scenes;
  CHECK(same<n>(f->visible, e->visible));
  CHECK(same<n>(f->occluded, e->occluded));
  CHECK(f->lines == e->lines);
  if (f->visible) CHECK(judge_line<n>(*f->visible, sc) == 0);
  if (f->occluded) CHECK(judge_line<n>(*f->occluded, sc) == 1);
  const auto [lazy, lazy_rule] = full_answer<K, n>(sc, true);
  const auto [full, full_rule] = full_answer<K, n>(sc, false);
  if (!full) {
    CHECK(full_rule == "visibility.undecided");
    ++t.undecided;
  }
  if (full && full->visibility == Visibility::Partial) ++t.partial;
  if (f->partial()) {
    ++t.answered;
    if (full) CHECK(full->visibility == Visibility::Partial);
    // The query from scratch proves it too, by the early step's candidates
    // (test_visibility_early.cpp) or these: its witnesses are judged.
    REQUIRE(lazy);
    CHECK(lazy->visibility == Visibility::Partial);
    REQUIRE(lazy->visible);
    REQUIRE(lazy->occluded);
    CHECK(judge_line<n>(*lazy->visible, sc) == 0);
    CHECK(judge_line<n>(*lazy->occluded, sc) == 1);
    return;
  }
  // The lazy query knows at least what the tree's decision does (the
  // pre-pass's lines and its done leaves' witnesses): it fails only where
  // that fails, and may settle a scene that leaves undecided.
  if (!lazy) CHECK(lazy_rule == full_rule);
  if (!lazy || !full) return;
  CHECK(lazy->visibility == full->visibility);
  // Its witnesses come from the pre-pass or from the first done leaves of
  // its depth-first build, so need not be the tree's: each is judged, and
  // it has one wherever the tree has.
  if (full->visible) CHECK(lazy->visible.has_value());
  if (full->occluded) CHECK(lazy->occluded.has_value());
  if (lazy->visible) CHECK(judge_line<n>(*lazy->visible, sc) == 0);
  if (lazy->occluded) CHECK(judge_line<n>(*lazy->occluded, sc) == 1);
  // A one-sided proof never contradicts the tree.
  if (f->visible) CHECK(full->visibility != Visibility::None);
  if (f->occluded) CHECK(full->visibility != Visibility::Full);
}

template <class K, std::size_t n>
Tally run_family(bool grid, std::size_t scenes, std::size_t max_occ, std::uint64_t seed) {
  gen::Rng rng(seed);
  Tally t;
  for (std::size_t i = 0; i < scenes; ++i) {
    const auto m = static_cast<std::size_t>(gen::uniform_int(rng, 0, static_cast<std::int64_t>(max_occ)));
    const Scene<n> sc = grid ? grid_scene<n>(rng, m) : random_scene<n>(rng, m);
    INFO("n = " << n << (grid ? " grid" : " random") << " scene " << i << ", " << m << " occluders");
    check_scene<K, n>(sc, t);
  }
  return t;
}

template <class K, std::size_t n>
void run_dimension(std::size_t scenes, std::size_t max_occ, std::uint64_t seed) {
  for (const bool grid : {false, true}) {
    const Tally t = run_family<K, n>(grid, scenes, max_occ, seed + (grid ? 1 : 0));
    INFO("n = " << n << (grid ? " grid" : " random") << ": " << t.answered << " of " << t.scenes
                << " answered (BSP partial on " << t.partial << "), " << t.skipped
                << " refused, BSP undecided on " << t.undecided);
    if (!grid) CHECK(t.answered > 0);  // the check above is not vacuous
  }
}

}  // namespace

TEST_CASE("the pre-pass proves partial only where the BSP does, with judged witnesses in n = 2 and 3") {
  run_dimension<Filtered, 2>(40, 6, 11);
  run_dimension<Filtered, 3>(30, 6, 21);
  run_dimension<Exact, 3>(6, 3, 31);
}

TEST_CASE("the pre-pass proves partial only where the BSP does, with judged witnesses in n = 4") {
  run_dimension<Filtered, 4>(6, 2, 41);
}

// The BSP of n = 5 scenes whose occluder reaches far into the shaft takes
// seconds to minutes (docs/benchmarks.md), so the fast case takes small
// occluders, and random and grid scenes are [slow].
TEST_CASE("the pre-pass proves partial only where the BSP does, with judged witnesses in n = 5") {
  const Pts<5> A = vis_test::slab_face<5>(0, 1, 0), B = vis_test::slab_face<5>(0, 1, 1);
  Tally t;
  check_scene<Filtered, 5>({A, B, {vis_test::slab_face<5>(0.4, 0.5, 0.5)}}, t);
  CHECK(t.answered == 1);
}

TEST_CASE("the pre-pass on random and grid scenes in n = 5", "[slow]") {
  run_dimension<Filtered, 5>(3, 1, 51);
}

TEST_CASE("the pre-pass stays out of full and none and never reads a zero sign as a proof") {
  const Pts<3> A = vis_test::slab_face<3>(0, 1, 0), B = vis_test::slab_face<3>(0, 1, 1);
  const Scene<3> empty{A, B, {}}, covered{A, B, {vis_test::slab_face<3>(-3, 3, 0.5)}};
  const Scene<3> middle{A, B, {vis_test::slab_face<3>(0.4, 0.5, 0.5)}};
  CHECK_FALSE(pre_pass<Filtered, 3>(empty).partial());
  CHECK_FALSE(pre_pass<Filtered, 3>(covered).visible);
  CHECK(pre_pass<Filtered, 3>(covered).occluded);
  CHECK(pre_pass<Filtered, 3>(middle).partial());
  // A wall through the centroids' line x = 0.5: the first pair and the
  // first aimed line lie in its plane (all signs zero) and prove nothing;
  // later candidates prove both witnesses.
  const Pts<3> plate{{0.5, 0, 0.2}, {0.5, 1, 0.2}, {0.5, 1, 0.8}, {0.5, 0, 0.8}};
  const Scene<3> wall{A, B, {plate}};
  Tally t;
  check_scene<Exact, 3>(wall, t);
  CHECK(t.answered == 1);
}

// Regression: an occluder with one corner just inside the shaft (the
// clustered n = 4 bench scene of seed 9; in n = 3 a triangle poking 0.001
// into the prism) blocks a set of lines of tiny but positive measure. Aimed
// at its vertex centroid, outside the shaft, the pre-pass missed them, and
// the tree's cell witnesses missed its thin occluded cells, so both ended
// in visibility.undecided; aimed at a point of O' inside conv(A u B)
// (blocker_point.hpp), both prove `partial`.
TEST_CASE("an occluder that only grazes the shaft is proven to block, in n = 3 and 4") {
  Tally t3;
  const Pts<3> tri{{0.999, 0.5, 0.5}, {1.3, 0.3, 0.45}, {1.3, 0.7, 0.55}};
  check_scene<Filtered, 3>({vis_test::slab_face<3>(0, 1, 0), vis_test::slab_face<3>(0, 1, 1), {tri}}, t3);
  CHECK(t3.answered == 1);
  CHECK(t3.undecided == 0);
  const Pts<4> A{{0, 0, 0, 0}, {1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}};
  const Pts<4> B{{0, 0, 0, 1}, {1, 0, 0, 1}, {0, 1, 0, 1}, {0, 0, 1, 1}};
  const Pts<4> O{{0.40783317636974115, 0.46459647421741912, 0.51158685212831523, 0.57821496319900056},
                 {0.3469390313290926, 0.36056763590398966, 0.52837800408235502, 0.4995541245246603},
                 {0.27169901491687909, 0.34401034498603478, 0.38331336856437848, 0.49386172061876088},
                 {0.33414525534541362, 0.36864207163844109, 0.50295938018676123, 0.56705758789803606}};
  Tally t4;
  check_scene<Filtered, 4>({A, B, {O}}, t4);
  CHECK(t4.answered == 1);
  CHECK(t4.undecided == 0);
}

// The aimed candidates on a shaft of several pieces: B's plane cuts A and
// A's plane cuts B (Sect. 4.3.5's interior configuration: the faces are
// split into regular and boundary pairs, each with its own side signs),
// with a small occluder and a wide one that only grazes the region between
// the faces.
TEST_CASE("aimed occluded witnesses on a shaft whose faces cut each other's planes") {
  const Pts<3> A{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  const Pts<3> B{{0, 0, 1}, {1, 0, 1}, {1, 1, -0.5}, {0, 1, -0.5}};
  const Pts<3> small{{0.4, 0.1, 0.4}, {0.6, 0.1, 0.45}, {0.5, 0.3, 0.5}};
  const Pts<3> graze{{0.999, 0.2, 0.3}, {1.5, 0.1, 0.3}, {1.5, 0.3, 0.35}};
  const std::size_t pieces = build_visibility<Filtered, 3>(A, B, {}).shaft.pieces.size();
  CHECK(pieces > 1);  // the aims meet several pieces and their side signs
  for (const auto& occ : {small, graze}) {
    Tally t;
    check_scene<Filtered, 3>({A, B, {occ}}, t);
    CHECK(t.scenes == 1);
    CHECK(t.undecided == 0);
  }
}
