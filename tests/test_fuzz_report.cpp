// The visibility report of nvis-fuzz (fuzz/nvis_fuzz/visibility_case.hpp,
// scene_outcomes.hpp): its per-generator counts are what the scenes end
// in, as the library's own entry points say on the same scenes (the
// reference: build_visibility and visibility called directly, outside the
// harness), and the outcomes a scene may not end in are failures: a
// refusal of a scene the generator promises valid, visibility.undecided
// when asked, an answer or witness the independent oracle
// (segment_oracle.hpp's exact sweep at n = 2) contradicts.
#include <catch2/catch.hpp>
#include <cstddef>
#include <cstdint>
#include <map>
#include <random>
#include <string>

#include "nvis/instances.hpp"
#include "nvis/kernels/kernels.hpp"
#include "nvis/visibility/visibility.hpp"
#include "nvis_fuzz/visibility_case.hpp"

namespace fz = nvis::fuzz;
using fz::Generator;

namespace {

// The outcome of a scene by the library alone: the answer's name or the
// rule it fails with.
std::string library_outcome(const fz::SceneInput<2>& in, nvis::BuildOptions o) {
  try {
    const auto s = nvis::build_visibility<nvis::Exact, 2>(in.a.pts, in.b.pts, fz::occluder_points<2>(in), o);
    return std::string(nvis::to_string(nvis::visibility(s).visibility));
  } catch (const nvis::Error& e) {
    return e.rule();
  }
}

bool has_failure(const fz::Report& rep, const std::string& check) {
  for (const auto& f : rep.failures())
    if (f.check == check) return true;
  return false;
}

// A slab scene, decided, with its answer and the exact sweep's.
struct Decided {
  fz::SceneInput<2> in;
  fz::SceneRun<2> run;
  std::string sweep;
};

Decided decided_slab_scene() {
  for (std::uint64_t seed = 1;; ++seed) {
    fz::Source src(seed);
    Decided d{fz::testing_scene<2>(Generator::Slabs, src), {}, ""};
    d.run = {fz::run_visibility<nvis::Exact, 2>(d.in, {}), fz::run_visibility<nvis::Filtered, 2>(d.in, {}),
             ""};
    if (!d.run.exact.answer || !d.run.exact.answer->occluded || !d.run.exact.answer->visible) continue;
    d.sweep = nvis::oracle::sweep_visibility(*fz::rat_scene<2>(d.in)).visibility;
    return d;
  }
}

}  // namespace

TEST_CASE("nvis-fuzz's outcome counts are the scenes' outcomes, per generator", "[fuzz]") {
  constexpr std::uint64_t kScenes = 8;
  fz::Report rep;
  std::map<std::string, std::map<std::string, std::uint64_t>> expected;
  for (Generator g : fz::kGenerators)
    for (std::uint64_t c = 0; c < kScenes; ++c) {
      fz::SceneSettings s;
      s.oracle = true;
      fz::Source src(1000 * c + static_cast<std::uint64_t>(g)), again = src;
      if (g == Generator::Fuzz) {
        const auto pool = fz::random_pool<2>(again);
        const auto in = fz::random_scene<2>(again, pool);
        ++expected[fz::name(g)][library_outcome(in, fz::random_options(again))];
        fz::check_visibility<2>(src, rep, fz::random_pool<2>(src), s);
      } else {
        const auto in = fz::testing_scene<2>(g, again);
        ++expected[fz::name(g)][library_outcome(in, fz::random_options(again))];
        fz::check_testing_scene<2>(g, src, rep, s);
      }
    }
  CHECK(rep.failures().empty());
  REQUIRE(rep.outcomes().rows().size() == std::size(fz::kGenerators));
  std::uint64_t scenes = 0;
  for (const auto& [key, row] : rep.outcomes().rows()) {
    INFO("generator " << key.second);
    CHECK(key.first == 2);
    CHECK(row.scenes == kScenes);
    CHECK(row.ended() == kScenes);
    CHECK(row.outcomes == expected[key.second]);
    scenes += row.scenes;
  }
  CHECK(rep.outcomes().adds_up());
  CHECK(rep.checks().at("visibility/n2") == scenes);
  CHECK(rep.checks().at("visibility/oracle/n2") == scenes);
}

TEST_CASE("nvis-fuzz fails a refusal of a scene its generator promises valid", "[fuzz]") {
  fz::Source src(7);
  fz::SceneInput<2> in = fz::testing_scene<2>(Generator::Slabs, src);
  in.a.pts = {in.a.pts[0], in.a.pts[0]};  // a face of one point spans no hyperplane
  REQUIRE(library_outcome(in, {}).starts_with("face."));
  for (Generator g : {Generator::Slabs, Generator::Fuzz}) {
    fz::Report rep;
    fz::visibility_scene<2>(rep, g, in, {}, src, {});
    const auto& row = rep.outcomes().rows().begin()->second;
    INFO("as a scene of " << fz::name(g));
    CHECK(row.scenes == 1);
    CHECK(row.outcome(library_outcome(in, {})) == 1);
    // The fuzz generator may draw such faces; the slabs never do.
    CHECK(has_failure(rep, "visibility/outcome/n2") == fz::promises_valid(g));
    CHECK(row.failed_scenes == (fz::promises_valid(g) ? 1u : 0u));
  }
}

TEST_CASE("nvis-fuzz's outcome rule: undecided only when asked, limits only under one", "[fuzz]") {
  fz::SceneSettings s;
  CHECK(fz::unexpected_outcome("partial", Generator::Slabs, s).empty());
  CHECK(fz::unexpected_outcome("visibility.undecided", Generator::Slabs, s).empty());
  CHECK(fz::unexpected_outcome("faces.coplanar", Generator::Fuzz, s).empty());
  CHECK_FALSE(fz::unexpected_outcome("faces.coplanar", Generator::Simplices, s).empty());
  CHECK_FALSE(fz::unexpected_outcome("limit.exceeded", Generator::Fuzz, s).empty());
  CHECK_FALSE(fz::unexpected_outcome("cone.inconsistent", Generator::Fuzz, s).empty());
  s.fail_on_undecided = true;
  s.cpu_seconds = 1;
  CHECK_FALSE(fz::unexpected_outcome("visibility.undecided", Generator::Fuzz, s).empty());
  CHECK(fz::unexpected_outcome("limit.exceeded", Generator::Fuzz, s).empty());
}

TEST_CASE("nvis-fuzz fails an answer or a witness the oracle contradicts", "[fuzz]") {
  const Decided d = decided_slab_scene();
  std::mt19937_64 rng(1);
  {
    fz::Report rep;
    fz::check_oracle<2>(rep, d.in, d.run, "slabs", 0, rng, "the scene");
    CHECK(rep.failures().empty());  // nvis and the sweep agree here
    CHECK(std::string(nvis::to_string(d.run.exact.answer->visibility)) == d.sweep);
  }
  {
    fz::SceneRun<2> wrong = d.run;
    wrong.exact.answer->visibility = wrong.filtered.answer->visibility =
        d.sweep == "none" ? nvis::Visibility::Full : nvis::Visibility::None;
    fz::Report rep;
    fz::check_oracle<2>(rep, d.in, wrong, "slabs", 0, rng, "the scene");
    CHECK(has_failure(rep, "visibility/oracle/n2"));
  }
  {
    fz::SceneRun<2> swapped = d.run;
    std::swap(swapped.filtered.answer->visible, swapped.filtered.answer->occluded);
    fz::Report rep;
    fz::check_oracle<2>(rep, d.in, swapped, "slabs", 0, rng, "the scene");
    CHECK(has_failure(rep, "visibility/oracle/n2"));
  }
}
