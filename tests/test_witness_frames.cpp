// Scenes of nvis-fuzz (seed 1, --visibility only) that ended in
// visibility.undecided: on frames far from the origin or scaled per axis,
// the double witness candidates lost the coordinates that matter (a plane of
// A rounded to the plane at infinity), so no candidate landed in a cell that
// holds real lines. The exactly computed candidates (exact_witness.hpp),
// and for a sliver the signs of the Pluecker form (grassmann.hpp), decide
// them: with every build option, Filtered printing Exact's answer and
// witnesses, and each witness passing the exact judge of
// judge_witness.hpp, which knows nothing of the line space. The n = 2
// answers are those of the exact angular sweep of segment_oracle.hpp.
#include <catch2/catch.hpp>
#include <string>
#include <vector>

#include "nvis/instances.hpp"
#include "nvis/kernels/kernels.hpp"
#include "nvis/testing/judged_scene.hpp"
#include "nvis/testing/segment_oracle.hpp"
#include "nvis/visibility/visibility.hpp"

using namespace nvis;
using vis_test::judge_line;
using vis_test::Pts;
using vis_test::same;
using vis_test::Scene;
namespace oracle = nvis::oracle;

namespace {

// Decided under every build option, with the same verdict; Filtered and
// Exact alike; witnesses judged.
template <std::size_t n>
Visibility decided_everywhere(const Scene<n>& sc) {
  std::optional<Visibility> first;
  for (int m = 0; m < 16; ++m) {
    const BuildOptions o{(m & 1) != 0, (m & 2) != 0, (m & 4) != 0, (m & 8) != 0};
    INFO("options: cull " << o.cull << " skip_uncut " << o.skip_uncut << " prune " << o.prune << " order "
                          << o.order);
    const auto e = visibility(build_visibility<Exact, n>(sc.a, sc.b, sc.occ, o));
    const auto f = visibility(build_visibility<Filtered, n>(sc.a, sc.b, sc.occ, o));
    CHECK(e.visibility == f.visibility);
    CHECK(same<n>(e.visible, f.visible));
    CHECK(same<n>(e.occluded, f.occluded));
    if (e.visible) CHECK(judge_line<n>(*e.visible, sc) == 0);
    if (e.occluded) CHECK(judge_line<n>(*e.occluded, sc) == 1);
    if (!first) first = e.visibility;
    CHECK(e.visibility == *first);
  }
  return *first;
}

// The exact answer of an n = 2 scene by the angular sweep of
// segment_oracle.hpp, which uses no line space.
std::string swept(const Scene<2>& sc) {
  const auto rs = oracle::make_rat_scene(sc.a, sc.b, sc.occ);
  REQUIRE(rs);
  const auto r = oracle::sweep_visibility(*rs);
  CHECK(r.grazing == 0);
  return r.visibility;
}

}  // namespace

TEST_CASE("witnesses on a frame near 2^66: H_A no longer rounds to the plane at infinity") {
  // Case 23 (n = 2): A and B share their first point; B and O1 repeat points.
  const Point<2> p{0x1.cp+62, -0x1p+61}, q{0x1.9cp+66, -0x1.32p+67}, r{0x1.84p+66, -0x1.7cp+65};
  const Scene<2> sc{
      {p, {0x1.6cp+66, 0x1.dp+65}},
      {p, q, q, q},
      {{p, r}, {{0x1p+62, 0x1.8p+61}, q, q, {0x1p+62, 0x1.8p+61}}, {r, {0x1.b8p+65, -0x1.36p+66}}}};
  // The sweep finds no clear line between the faces.
  REQUIRE(swept(sc) == "none");
  CHECK(decided_everywhere<2>(sc) == Visibility::None);
}

TEST_CASE("witnesses on a frame scaled 2^-60 and 2^60 per axis") {
  // Case 1 (n = 2): A and B share a point; O0 touches A, O1 lies on H_B.
  const Point<2> p{-0x1.15acd1c8c5fp-16, -0x1.c3ecbd98303p+104},
      q{-0x1.d4dafcc6b3cp-18, -0x1.f2b17bc7793p+104};
  const Scene<2> sc{{p, {-0x1.456ap-43, -0x1.8d828p+77}},
                    {p, q, q, q},
                    {{p, {0x1.d19ap-46, 0x1.b0fcp+76}},
                     {{-0x1.2b4c7b7b7bf8p-15, -0x1.666341399e3p+104}, q, q},
                     {q, p},
                     {q, p}}};
  // The sweep finds no clear line between the faces.
  REQUIRE(swept(sc) == "none");
  CHECK(decided_everywhere<2>(sc) == Visibility::None);
}

TEST_CASE("witnesses of a 3-D scene without occluders on a frame of scales 2^20, 2^33, 2^54") {
  // Case 3 (n = 3): no occluder, so every real line between A and B is
  // visible and the answer is full; it was undecided.
  const Point<3> a0{-0x1.cp+22, 0x1p+34, -0x1p+54},
      b1{-0x1.c70835c237dep+67, -0x1.25406e6b3c43p+81, -0x1.0693439823bap+102};
  const Scene<3> sc{{a0,
                     {-0x1.c70835c237e6p+67, -0x1.25406e6b3c49p+81, -0x1.0693439823b4p+102},
                     {-0x1.c70835c237d8p+67, -0x1.25406e6b3c4p+81, -0x1.0693439823bap+102},
                     a0},
                    {{0x1p+21, -0x1.8p+34, 0x0p+0}, b1, {0x1p+22, 0x1.8p+35, -0x1.4p+56}, b1},
                    {}};
  CHECK(decided_everywhere<3>(sc) == Visibility::Full);
}

TEST_CASE(
    "an occluded sliver within 2^-60 of its cell's boundary is proven real by the Pluecker form's signs") {
  // Case 35 (n = 3, seed 1): frame of scales 2^-958, 2^981, 2^991. The
  // occluded leaves hold real lines only in slivers along the quadric that
  // no candidate with double end points lands in; they were undecided.
  // Vertex segments on which the Pluecker form takes both signs prove them
  // real (grassmann.hpp, meets_grassmannian), so the answer is partial,
  // with or without an occluded witness, under every build option.
  const Point<3> a0{0x1.7413c2cp-958, 0x1.2b1c66f8p+981, 0x1.eb858578p+991},
      a1{0x1.8p-985, -0x1p+953, 0x0p+0}, a2{0x1.d0538a9p-958, -0x1.a58f72p+978, -0x1.c1d31bap+989},
      o1{-0x1.ea8p-978, 0x1.9b2p+962, 0x1.859p+974};
  const Scene<3> sc{{a0, a1, a2, a1, a2},
                    {{0x1.7413c28p-958, 0x1.2b1c66d8p+981, 0x1.eb85859p+991},
                     {-0x1p-986, -0x1.8p+954, 0x1.7fffffffffff4p+963},
                     {0x1.d0538a5p-958, -0x1.a58f73p+978, -0x1.c1d31b4p+989}},
                    {{a1,
                      {-0x1.7413c26p-958, -0x1.2b1c6718p+981, -0x1.eb858578p+991},
                      {0x1.d0538acp-959, -0x1.a58f728p+977, -0x1.c1d31bap+988}},
                     {a0, o1, {0x1.170ed1ecp-958, 0x1.c0aa9a3cp+980, 0x1.70a4242cp+991}, o1}}};
  CHECK(decided_everywhere<3>(sc) == Visibility::Partial);
}
