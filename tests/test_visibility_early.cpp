// The pre-pass before the shaft (early.hpp), n = 2..5. References that do
// not share its code: the full BSP's answer (visibility(build_visibility),
// which never takes the early step) and the exact segment oracle
// (segment_oracle.hpp, mpq_class only) for every witness it proves.
// Filtered and Exact must prove the same witnesses from the same number of
// candidates, and the query from scratch must return the step's answer.
// Random and grid scenes (prepass_scenes.hpp) with 0 .. 3 occluders; each
// family must have answered some scenes and left some to the shaft.
#include <catch2/catch.hpp>
#include <optional>
#include <string>

#include "cases_ran.hpp"
#include "nvis/instances.hpp"
#include "nvis/kernels/kernels.hpp"
#include "nvis/testing/prepass_scenes.hpp"
#include "nvis/testing/segment_oracle.hpp"
#include "nvis/visibility/visibility.hpp"

using namespace nvis;
using vis_test::Scene;

namespace {

struct Tally {
  std::size_t scenes = 0, answered = 0, left = 0;
};

template <class K, std::size_t n>
std::optional<EarlyPrepass<n>> early(const Scene<n>& sc, std::string& rule) {
  try {
    return early_prepass<K, n>(input_faces<K, n>(sc.a, sc.b, sc.occ));
  } catch (const Error& e) {
    rule = e.rule();
    return std::nullopt;
  }
}

template <std::size_t n>
oracle::Verdict verdict(const Segment<n>& w, const oracle::RatScene& rs) {
  return oracle::line_verdict(oracle::to_rat(w.a), oracle::to_rat(w.b), rs);
}

template <std::size_t n>
void check_answer(const Scene<n>& sc, const VisibilityAnswer<n>& a) {
  const auto rs = oracle::make_rat_scene(sc.a, sc.b, sc.occ);
  REQUIRE(rs);
  REQUIRE(a.visible);
  CHECK(verdict<n>(*a.visible, *rs) == oracle::Verdict::Clear);
  if (a.occluded) CHECK(verdict<n>(*a.occluded, *rs) == oracle::Verdict::Blocked);
  CHECK(a.occluded.has_value() == (a.visibility == Visibility::Partial));
  try {
    CHECK(visibility(build_visibility<Filtered, n>(sc.a, sc.b, sc.occ)).visibility == a.visibility);
  } catch (const Error& e) {
    CHECK(std::string(e.rule()) == "visibility.undecided");  // the BSP's residue (docs/visibility.md)
  }
  const auto lazy = visibility<Filtered, n>(sc.a, sc.b, sc.occ);
  CHECK(lazy.visibility == a.visibility);
  CHECK(vis_test::same<n>(lazy.visible, a.visible));
  CHECK(vis_test::same<n>(lazy.occluded, a.occluded));
}

template <std::size_t n>
void check_scene(const Scene<n>& sc, Tally& t) {
  std::string rf, re;
  const auto f = early<Filtered, n>(sc, rf);
  const auto e = early<Exact, n>(sc, re);
  REQUIRE(rf == re);
  if (!f || !f->ran) return;
  ++t.scenes;
  CHECK(vis_test::same<n>(f->witnesses.visible, e->witnesses.visible));
  CHECK(vis_test::same<n>(f->witnesses.occluded, e->witnesses.occluded));
  CHECK(f->witnesses.lines == e->witnesses.lines);
  if (const auto a = f->answer()) {
    ++t.answered;
    check_answer<n>(sc, *a);
  } else {
    ++t.left;
  }
}

template <std::size_t n>
void run(bool grid, std::size_t scenes, std::int64_t max_occ, std::uint64_t seed) {
  gen::Rng rng(seed);
  Tally t;
  for (std::size_t i = 0; i < scenes; ++i) {
    const auto m = static_cast<std::size_t>(gen::uniform_int(rng, 0, max_occ));
    const Scene<n> sc = grid ? vis_test::grid_scene<n>(rng, m) : vis_test::random_scene<n>(rng, m);
    INFO("n = " << n << (grid ? " grid" : " random") << " scene " << i << ", " << m << " occluders");
    check_scene<n>(sc, t);
  }
  INFO("n = " << n << (grid ? " grid" : " random") << ": " << t.answered << " of " << t.scenes
              << " answered, " << t.left << " left to the shaft");
  CHECK(t.answered > 0);
  if (!grid) CHECK(t.left > 0);
  nvis_test::require_ran(t.scenes, "early pre-pass scenes");
}

}  // namespace

TEST_CASE("the early pre-pass answers as the BSP does, with witnesses the exact oracle confirms, n = 2, 3") {
  run<2>(false, 60, 3, 101);
  run<2>(true, 60, 3, 102);
  run<3>(false, 60, 3, 103);
  run<3>(true, 60, 3, 104);
}

TEST_CASE("the early pre-pass answers as the BSP does, n = 4") {
  run<4>(false, 12, 1, 105);
  run<4>(true, 12, 1, 106);
}

// The n = 5 BSP of an occluder reaching far into the shaft takes seconds
// to minutes (docs/benchmarks.md): empty scenes and one small slab only.
TEST_CASE("the early pre-pass answers as the BSP does, n = 5") {
  const auto A = vis_test::slab_face<5>(0, 1, 0), B = vis_test::slab_face<5>(0, 1, 1);
  Tally t;
  check_scene<5>({A, B, {}}, t);
  check_scene<5>({A, B, {vis_test::slab_face<5>(0.4, 0.5, 0.5)}}, t);
  CHECK(t.answered == 2);
}
