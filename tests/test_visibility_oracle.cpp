// Independent reference: an exact rational oracle that does not use nvis's
// line space, geometry or kernels (testing/include/nvis/testing/
// segment_oracle.hpp, on GMP's mpq_class), for `visibility` in n = 2..5.
//   n = 2: the exact answer of an angular sweep over the cells of lines
//     through no critical point; nvis's answer must be it.
//   n = 3..5: refutation by random rational segments from relint A to
//     relint B, each judged exactly against every occluder: a clear one
//     refutes `none`, a blocked one `full`.
//   every n: each witness line the answer returns must stab both relative
//     interiors, and its segment between A and B must be clear (visible
//     witness) or blocked (occluded witness), robustly; an answer `none`
//     has no visible witness and `full` no occluded one; a scene with a
//     face spanning no hyperplane must be refused with a face.* rule, one
//     with A and B in one hyperplane with faces.coplanar.
// Scenes: the fuzz harness's visibility scenes (fuzz/nvis_fuzz/
// gen_scenes.hpp: shared points, touching, coplanar, overlapping and
// between-the-faces occluders on dyadic frames of scales up to 2^+-1000),
// and testing/'s generators (random_scenes.hpp): slab faces and boxes with
// slabs, walls and boxes between, random simplices with occluders spanned
// by points between them, and for n = 3 the hidden walls
// of walls.hpp. Filtered's query from scratch at every n, its tree's
// decision for n <= 3, Exact's query for n = 2. Scenes (fuzz + testing/):
// n = 2, 50 + 20 fast and 950 + 400 [slow]; n = 3, 10 + 5 fast, 290 + 100
// and the two walls [slow]; n = 4, 20 + 25 and n = 5, 6 + 10, [slow]. The
// fast part also runs under the sanitizers. NVIS_SEED sets the seed
// (printed); a run that decided no scene fails.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <optional>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "nvis/instances.hpp"
#include "nvis/kernels/kernels.hpp"
#include "nvis/testing/inputs.hpp"
#include "nvis/testing/random_scenes.hpp"
#include "nvis/testing/segment_oracle.hpp"
#include "nvis/testing/visibility_scenes.hpp"
#include "nvis/testing/walls.hpp"
#include "nvis/visibility/visibility.hpp"
#include "nvis_fuzz/scene_generators.hpp"

namespace {

using nvis::Exact;
using nvis::Filtered;
using nvis::Point;
using nvis::Visibility;
namespace oracle = nvis::oracle;

template <std::size_t n>
using Pts = std::vector<Point<n>>;

template <std::size_t n>
struct Scene {
  Pts<n> a, b;
  std::vector<Pts<n>> occ;
};

std::uint64_t seed() {
  static const std::uint64_t s = nvis::gen::printed_seed("test_visibility_oracle", 20261222);
  return s;
}

struct Tally {
  std::size_t scenes = 0, decided = 0, confirmed = 0, refused = 0, undecided = 0, witnesses = 0;
  std::size_t none = 0, partial = 0, full = 0;
  oracle::Samples samples;
};

// nvis's answer, or the rule it fails with.
template <std::size_t n>
struct Answer {
  std::optional<nvis::VisibilityAnswer<n>> answer;
  std::string rule;
};

template <class K, std::size_t n>
Answer<n> query(const Scene<n>& s, bool tree) {
  try {
    if (tree) return {nvis::visibility(nvis::build_visibility<K, n>(s.a, s.b, s.occ)), ""};
    return {nvis::visibility<K, n>(s.a, s.b, s.occ), ""};
  } catch (const nvis::Error& e) {
    return {std::nullopt, e.rule()};
  }
}

template <std::size_t n>
oracle::RatVec rat(const Point<n>& p) {
  return oracle::to_rat(p);
}

// Every witness judged by the oracle; none where the answer excludes it.
// Returns which kinds of segment the witnesses show: {clear, blocked}.
template <std::size_t n>
std::pair<bool, bool> check_witnesses(const nvis::VisibilityAnswer<n>& a, const oracle::RatScene& rs,
                                      Tally& t) {
  std::pair<bool, bool> shown{false, false};
  if (a.visible) {
    const auto v = oracle::line_verdict(rat<n>(a.visible->a), rat<n>(a.visible->b), rs);
    INFO("visible witness: " << oracle::to_string(v));
    CHECK(v == oracle::Verdict::Clear);
    CHECK(a.visibility != Visibility::None);
    shown.first = v == oracle::Verdict::Clear;
    ++t.witnesses;
  }
  if (a.occluded) {
    const auto v = oracle::line_verdict(rat<n>(a.occluded->a), rat<n>(a.occluded->b), rs);
    INFO("occluded witness: " << oracle::to_string(v));
    CHECK(v == oracle::Verdict::Blocked);
    CHECK(a.visibility != Visibility::Full);
    shown.second = v == oracle::Verdict::Blocked;
    ++t.witnesses;
  }
  return shown;
}

void count(Visibility v, Tally& t) {
  t.none += v == Visibility::None;
  t.partial += v == Visibility::Partial;
  t.full += v == Visibility::Full;
}

// The oracle's verdict on the scene: the sweep's answer for n = 2, or the
// samples' refutation for n >= 3 (computed once, shared by the queries).
template <std::size_t n>
struct Reference {
  std::optional<oracle::RatScene> scene;
  bool coplanar = false;
  std::string exact;  // n = 2
  oracle::Samples samples;
};

template <std::size_t n>
Reference<n> reference(const Scene<n>& s, std::size_t samples, std::mt19937_64& rng) {
  Reference<n> r;
  r.scene = oracle::make_rat_scene(s.a, s.b, s.occ);
  if (!r.scene) return r;
  r.coplanar = oracle::in_hyperplane(r.scene->a, r.scene->b);
  if (r.coplanar) return r;
  if constexpr (n == 2) {
    const auto sw = oracle::sweep_visibility(*r.scene);
    INFO("sweep: " << sw.lines << " lines, " << sw.between << " between A and B");
    CHECK(sw.grazing == 0);  // a sample line on a critical pencil: an oracle bug
    CHECK(sw.visibility != "undetermined");
    r.exact = sw.visibility;
  } else {
    r.samples = oracle::sample_segments(*r.scene, samples, rng);
  }
  return r;
}

// One query of nvis against the oracle.
template <std::size_t n>
void judge(const Answer<n>& q, const Reference<n>& r, Tally& t) {
  INFO("nvis: " << (q.answer ? std::string(nvis::to_string(q.answer->visibility)) : q.rule));
  if (!r.scene) {
    CHECK(q.rule.starts_with("face."));
    return void(++t.refused);
  }
  if (r.coplanar) {
    CHECK(q.rule == "faces.coplanar");
    return void(++t.refused);
  }
  if (!q.answer) {
    CHECK(q.rule == "visibility.undecided");
    return void(++t.undecided);
  }
  const std::string got(nvis::to_string(q.answer->visibility));
  const auto [clear, blocked] = check_witnesses<n>(*q.answer, *r.scene, t);
  if constexpr (n == 2) {
    INFO("sweep: " << r.exact);
    CHECK(got == r.exact);
    ++t.confirmed;
  } else {
    INFO("samples: " << r.samples.clear << " clear, " << r.samples.blocked << " blocked, "
                     << r.samples.grazing << " grazing");
    CHECK(oracle::refuted(got, r.samples).empty());
    // Confirmed, not only unrefuted: each kind of segment the answer claims
    // was shown by a sample or a checked witness.
    const bool c = clear || r.samples.clear > 0, b = blocked || r.samples.blocked > 0;
    t.confirmed += got == oracle::answer(c, b);
  }
  count(q.answer->visibility, t);
  ++t.decided;
}

template <std::size_t n>
void check_scene(const Scene<n>& s, std::size_t samples, std::mt19937_64& rng, Tally& t) {
  ++t.scenes;
  const Reference<n> r = reference<n>(s, samples, rng);
  t.samples.clear += r.samples.clear;
  t.samples.blocked += r.samples.blocked;
  t.samples.grazing += r.samples.grazing;
  {
    INFO("Filtered, from scratch");
    judge<n>(query<Filtered, n>(s, false), r, t);
  }
  if constexpr (n <= 3) {
    INFO("Filtered, the tree's decision");
    judge<n>(query<Filtered, n>(s, true), r, t);
  }
  if constexpr (n == 2) {
    INFO("Exact, from scratch");
    judge<n>(query<Exact, n>(s, false), r, t);
  }
}

void print(const char* what, std::size_t n, const Tally& t) {
  std::printf(
      "test_visibility_oracle: %s n=%zu: %zu scenes, %zu answers judged (%zu none, %zu partial, %zu full; "
      "%zu "
      "confirmed), %zu refused, %zu undecided, %zu witnesses; segments %zu clear, %zu blocked, %zu grazing\n",
      what, n, t.scenes, t.decided, t.none, t.partial, t.full, t.confirmed, t.refused, t.undecided,
      t.witnesses, t.samples.clear, t.samples.blocked, t.samples.grazing);
}

// Segments per scene for n >= 3.
template <std::size_t n>
constexpr std::size_t kSamples = n == 3 ? 400 : (n == 4 ? 300 : 200);

// ------------------------------------------------------------------ scenes

template <std::size_t n>
Scene<n> scene_of(nvis::gen::PointScene<n> p) {
  return Scene<n>{std::move(p.a), std::move(p.b), std::move(p.occ)};
}

template <std::size_t n>
Scene<n> fuzz_scene(std::uint64_t index) {
  return scene_of<n>(nvis::fuzz::fuzz_point_scene<n>(seed() * 1000003u + index));
}

// Fuzz scenes first .. last - 1 (each its own seed, so a range is the same
// scenes whatever ran before).
template <std::size_t n>
void run_fuzz_scenes(std::size_t first, std::size_t last) {
  std::mt19937_64 rng(seed() + n + first);
  Tally t;
  for (std::size_t i = first; i < last; ++i) {
    INFO("fuzz scene " << i << " (n = " << n << ", seed " << seed() << ")");
    check_scene<n>(fuzz_scene<n>(i), kSamples<n>, rng, t);
  }
  print("fuzz scenes", n, t);
  REQUIRE(t.decided > 0);
}

// `stream` picks the generator's stream, so that the fast and the [slow]
// runs draw different scenes.
template <std::size_t n>
void run_testing_scenes(std::size_t stream, std::size_t slabs, std::size_t simplices) {
  std::mt19937_64 rng(seed() + 10 + n + 100 * stream);
  Tally t;
  for (std::size_t i = 0; i < slabs; ++i) {
    INFO("slab scene " << i << " (n = " << n << ", stream " << stream << ")");
    check_scene<n>(scene_of<n>(nvis::gen::slab_scene<n>(rng)), kSamples<n>, rng, t);
  }
  for (std::size_t i = 0; i < simplices; ++i) {
    INFO("simplex scene " << i << " (n = " << n << ", stream " << stream << ")");
    check_scene<n>(scene_of<n>(nvis::gen::simplex_scene<n>(rng)), kSamples<n>, rng, t);
  }
  print("testing/ scenes", n, t);
  REQUIRE(t.decided > 0);
}

void run_walls() {
  std::mt19937_64 rng(seed());
  Tally t;
  const auto a = nvis::gen::unit_square(0), b = nvis::gen::unit_square(1);
  for (const auto& wall : {nvis::gen::tiled_wall(2), nvis::gen::windowed_wall(3, 1.5 / 3 / 6)})
    check_scene<3>(Scene<3>{a, b, wall}, 2000, rng, t);
  print("walls", 3, t);
  CHECK(t.none == 2);     // the tiled wall, in both queries
  CHECK(t.partial == 2);  // the narrow plates
}

}  // namespace

// Each source runs a few scenes in the fast part, which also runs under
// the sanitizers (there 10 s), and many more in [slow] (Release only).
TEST_CASE("visibility against the exact sweep, n = 2: fuzz scenes", "[oracle]") {
  run_fuzz_scenes<2>(0, 50);
}

TEST_CASE("visibility against the exact sweep, n = 2: more fuzz scenes", "[oracle][slow]") {
  run_fuzz_scenes<2>(50, 1000);
}

TEST_CASE("visibility against the exact sweep, n = 2: slabs and simplices", "[oracle]") {
  run_testing_scenes<2>(0, 10, 10);
}

TEST_CASE("visibility against the exact sweep, n = 2: more slabs and simplices", "[oracle][slow]") {
  run_testing_scenes<2>(1, 200, 200);
}

TEST_CASE("visibility against random exact segments, n = 3: fuzz scenes", "[oracle]") {
  run_fuzz_scenes<3>(0, 10);
}

TEST_CASE("visibility against random exact segments, n = 3: more fuzz scenes", "[oracle][slow]") {
  run_fuzz_scenes<3>(10, 300);
}

TEST_CASE("visibility against random exact segments, n = 3: slabs and simplices", "[oracle]") {
  run_testing_scenes<3>(0, 3, 2);
}

TEST_CASE("visibility against random exact segments, n = 3: more slabs and simplices, walls",
          "[oracle][slow]") {
  run_testing_scenes<3>(1, 60, 40);
  run_walls();
}

TEST_CASE("visibility against random exact segments, n = 4", "[oracle][slow]") {
  run_fuzz_scenes<4>(0, 20);
  run_testing_scenes<4>(0, 15, 10);
}

TEST_CASE("visibility against random exact segments, n = 5", "[oracle][slow]") {
  run_fuzz_scenes<5>(0, 6);
  run_testing_scenes<5>(0, 6, 4);
}
