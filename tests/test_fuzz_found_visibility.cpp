// Regressions found by the visibility generators of nvis-fuzz
// (fuzz/nvis_fuzz/check_visibility.hpp), reduced by hand.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstddef>
#include <random>
#include <string>
#include <tuple>
#include <vector>

#include "nvis/instances.hpp"
#include "nvis/kernels/kernels.hpp"
#include "nvis/testing/segment_oracle.hpp"
#include "nvis/testing/visibility_scenes.hpp"
#include "nvis/visibility/visibility.hpp"

using namespace nvis;

namespace {

template <class K, std::size_t n>
Visibility answer_with(const vis_test::Pts<n>& a, const vis_test::Pts<n>& b,
                       const std::vector<vis_test::Pts<n>>& occ, BuildOptions o) {
  return visibility(build_visibility<K, n>(a, b, occ, o)).visibility;
}

// Every combination of the build options.
std::vector<BuildOptions> all_options() {
  std::vector<BuildOptions> out;
  for (int m = 0; m < 8; ++m) out.push_back({(m & 1) != 0, (m & 2) != 0, (m & 4) != 0});
  return out;
}

template <class K, std::size_t n>
void coplanar_occluders_block_nothing() {
  const auto A = vis_test::slab_face<n>(0, 1, 0), B = vis_test::slab_face<n>(0, 1, 1);
  const auto in_a = vis_test::slab_face<n>(-1, 2, 0), in_b = vis_test::slab_face<n>(-1, 2, 1);
  for (const BuildOptions& o : all_options()) {
    INFO("n = " << n << ", kernel " << K::name << ", cull " << o.cull << " skip_uncut " << o.skip_uncut
                << " prune " << o.prune);
    CHECK(answer_with<K, n>(A, B, {A}, o) == Visibility::Full);
    CHECK(answer_with<K, n>(A, B, {in_a}, o) == Visibility::Full);
    CHECK(answer_with<K, n>(A, B, {in_b, B}, o) == Visibility::Full);
  }
}

// The exact answer of an n = 2 scene by the angular sweep of
// segment_oracle.hpp, which uses no line space.
std::string swept(const vis_test::Pts<2>& a, const vis_test::Pts<2>& b,
                  const std::vector<vis_test::Pts<2>>& occ) {
  const auto rs = nvis::oracle::make_rat_scene(a, b, occ);
  REQUIRE(rs);
  return nvis::oracle::sweep_visibility(*rs).visibility;
}

// Filtered builds Exact's tree: the same nodes, plane numbers and sources,
// the same hyperplanes (both exact values are primitive, so equal up to a
// positive factor means equal), the same counts; and both trees give the
// exact sweep's answer.
template <std::size_t n>
void same_tree(const vis_test::Pts<n>& a, const vis_test::Pts<n>& b, const std::vector<vis_test::Pts<n>>& occ,
               BuildOptions o) {
  static_assert(n == 2, "the exact sweep is an n = 2 oracle");
  const auto e = build_visibility<Exact, n>(a, b, occ, o);
  const auto f = build_visibility<Filtered, n>(a, b, occ, o);
  const std::string want = swept(a, b, occ);
  CHECK(std::string(to_string(visibility(e).visibility)) == want);
  CHECK(std::string(to_string(visibility(f).visibility)) == want);
  REQUIRE(e.nodes.size() == f.nodes.size());
  CHECK(e.roots == f.roots);
  for (std::size_t i = 0; i < e.nodes.size(); ++i) {
    INFO("node " << i);
    CHECK(e.nodes[i].plane == f.nodes[i].plane);
    CHECK(e.nodes[i].label == f.nodes[i].label);
    if (e.nodes[i].leaf()) continue;
    CHECK(e.nodes[i].pos == f.nodes[i].pos);
    CHECK(e.nodes[i].neg == f.nodes[i].neg);
  }
  REQUIRE(e.planes.size() == f.planes.size());
  for (std::size_t k = 0; k < e.planes.size(); ++k) {
    INFO("plane " << k);
    CHECK(e.planes[k] == Filtered::exact(f.planes[k]));
    CHECK(e.sources[k].piece == f.sources[k].piece);
    CHECK(e.sources[k].occluder == f.sources[k].occluder);
    CHECK(e.sources[k].flat == f.sources[k].flat);
  }
  CHECK(e.stats.inner_nodes == f.stats.inner_nodes);
  CHECK(e.stats.visible_leaves == f.stats.visible_leaves);
  CHECK(e.stats.occluded_leaves == f.stats.occluded_leaves);
  CHECK(e.stats.empty_leaves == f.stats.empty_leaves);
}

}  // namespace

// nvis-fuzz --seed 1 --dim 2 --visibility only, case 21: with cull off, an
// occluder lying in H_A (A itself, overlapping it) was given its planes and
// labelled every line through it occluded, so the answer was none instead of
// full and depended on the build options. O' (the occluder clipped to the
// wedge between H_A and H_B) is empty there and blocks nothing, whatever
// the options (blocker.hpp).
TEST_CASE("fuzz found: occluders in H_A or H_B block nothing with culling off") {
  coplanar_occluders_block_nothing<Exact, 2>();
  coplanar_occluders_block_nothing<Filtered, 2>();
  coplanar_occluders_block_nothing<Filtered, 3>();
}

// nvis-fuzz --seed 1 --dim 2 --visibility only --cases 1000 (cases 87, 312,
// 342, 499, 787, 922), reduced by removing occluders and points while the
// trees still differed: one occluder, met by both shaft pieces, so the
// second piece looks its planes up in the builder's table of shared planes
// (plane_table.hpp). The table hashed rounded doubles: Exact rounded its
// exact values, Filtered the midpoint of a fresh plane's interval, and the
// two fell on either side of a grid line of the key, so Filtered missed the
// copy of a plane of piece 0 (or of piece 1 in a four-piece shaft) that
// Exact found, stored it again under another number, and a cell whose side
// Exact knew from the copy got its vertices' signs instead; the trees had
// different shapes (the same answers). The key is now the exact primitive
// vector.
TEST_CASE("fuzz found: Filtered and Exact find the same shared planes and build the same tree") {
  using P = vis_test::Pts<2>;
  const BuildOptions skip{false, true, false}, prune{false, false, true}, both{false, true, true};
  SECTION("case 87") {
    same_tree<2>(P{{0x1.8p+61, 0x1.4p+62}, {-0x1.3c8p+72, 0x1.972ep+76}},
                 P{{0x1.f75f23d47d8p+104, -0x1.4079a33e034p+104}, {-0x1.4p+62, -0x1.4p+62}},
                 {P{{-0x1.4p+62, -0x1.4p+62}, {0x1.341p+75, 0x1.b6fap+75}}}, skip);
  }
  SECTION("case 312") {
    same_tree<2>(P{{-0x1.87e88p+79, -0x1.a183p+79}, {-0x1.b97p+72, 0x1.2e28p+77}},
                 P{{0x0p+0, -0x1.cp+62}, {0x1p+61, -0x1.cp+62}},
                 {P{{-0x1.4p+62, 0x1p+62}, {-0x1.87e83p+80, -0x1.a1834p+80}}}, prune);
  }
  SECTION("case 342") {
    same_tree<2>(
        P{{0x1.35ba395f2ce4p+89, 0x1.987348f070ffp+88}, {0x1p+41, -0x1.cp+42}},
        P{{0x1.35ba395f2ce6p+89, 0x1.987348f070ffp+88}, {0x1.35ba395f2ce7p+87, 0x1.987348f070eap+86}},
        {P{{0x1p+42, -0x1p+42}, {0x1.8328c7b6f81fp+89, 0x1.fe901b2c8d3fcp+88}}}, prune);
  }
  SECTION("case 499") {
    same_tree<2>(
        P{{-0x1.efaaa2e612b6p+108, 0x1.ef47ccd12dc8p+107}, {0x0p+0, -0x1p+60}},
        P{{-0x1.f5545cc257ap+103, -0x1.0b8332ed23p+103}, {-0x1.cp+62, 0x1.8p+61}},
        {P{{-0x1.efaaa2e612bdp+107, 0x1.ef47ccd12dcep+106}, {0x1.efaaa2e612bdp+105, -0x1.ef47ccd12de2p+104}}},
        prune);
  }
  SECTION("case 787") {
    same_tree<2>(P{{0x1.20917cp+89, 0x1.7323848p-32}, {0x1.1fe97faap+89, 0x1.73f22aacp-32}},
                 P{{0x1.524c8p+77, 0x1.36294p-42}, {0x1.20317e18p+89, 0x1.73999a5p-32}},
                 {P{{0x1.4p+62, -0x1.2p-57}, {0x1.20c001bp+89, 0x1.745b658p-32}}}, both);
  }
  SECTION("case 922") {
    same_tree<2>(P{{-0x1.8p-971, -0x1p+940}, {-0x1p-969, 0x1.8p+940}},
                 P{{0x1p-970, 0x1.8p+940}, {-0x1.68p-969, -0x1.7p+941}},
                 {P{{-0x1.cp-970, 0x1.4p+940}, {-0x1p-971, -0x1.4p+940}}}, skip);
  }
}

// nvis-fuzz --seed 19 --dim 4 --case 133 --visibility only (a frame of
// 2^-996 .. 2^1005; B shares a vertex with A and nearly lies in H_A, O0
// touches B, O1 lies in H_B): no occluder blocks lines of positive measure,
// yet a visible leaf that no witness or proof settled made the query fail
// with visibility.undecided, under every build option, in both kernels, and
// even without occluders; with the axes scaled by powers of two the tree
// answered `full` with culling off and stayed undecided with it on. The
// answer is `full` whatever the visible leaves hold once the occluded label
// is absent, and now says so. References: without occluders `full` is the
// definition (PROTOCOL.md, `visible`); with them, the oracle's random exact
// segments find none blocked (segment_oracle.hpp).
namespace {

namespace case133 {
const vis_test::Pts<4> A = {
    {-0x1.f10e9410b458p-948, -0x1.43939bd968acp+1001, -0x1.247f25920448p-940, 0x1.75a9925a6ec2p+983},
    {0x1.cp-994, -0x1.4p+955, 0x1.4p-985, 0x1.4p+938},
    {0x0p+0, -0x1p+953, 0x1p-985, 0x1p+938},
    {-0x1.f10e9410b456p-948, -0x1.43939bd968aap+1001, -0x1.247f2592044cp-940, 0x1.75a9925a6ebcp+983}};
const vis_test::Pts<4> B = {
    {-0x1.f10e9410b456p-947, -0x1.43939bd968a98p+1002, -0x1.247f2592045p-939, 0x1.75a9925a6eb8p+984},
    {0x1.cp-994, -0x1.4p+955, 0x1.4p-985, 0x1.4p+938},
    {-0x1.f10e9410b462p-948, -0x1.43939bd968adp+1001, -0x1.247f25920446p-940, 0x1.75a9925a6ec2p+983},
    {-0x1.f10e9410b456p-948, -0x1.43939bd968adp+1001, -0x1.247f25920444p-940, 0x1.75a9925a6ebep+983}};
const vis_test::Pts<4> O0 = {
    {-0x1.f10e9410b46ep-948, -0x1.43939bd968adp+1001, -0x1.247f25920448p-940, 0x1.75a9925a6ec6p+983},
    {-0x1.f10e9410b456p-948, -0x1.43939bd968adp+1001, -0x1.247f25920444p-940, 0x1.75a9925a6ebep+983},
    {0x1.f10e9410b45dp-947, 0x1.43939bd968a48p+1002, 0x1.247f2592045ap-939, -0x1.75a9925a6eaep+984},
    {0x1.cp-996, -0x1p+954, 0x1.1p-985, 0x1.1p+938}};
const vis_test::Pts<4> O1 = {
    {-0x1.f10e9410b462p-948, -0x1.43939bd968adp+1001, -0x1.247f25920446p-940, 0x1.75a9925a6ec2p+983},
    {-0x1.cp-995, -0x1p+956, 0x1.fp-984, 0x1.ap+938},
    {-0x1.74caef0c874b4p-947, -0x1.e55d69c61d01p+1001, -0x1.b6beb85b066ep-940, 0x1.183f2dc3d30fp+984},
    {-0x1.b2ecc18e9dcdp-944, -0x1.1b21285e3b923p+1005, -0x1.ffde81bf8797p-937, 0x1.46f4600f20ddp+987}};
}  // namespace case133

// The scene with each axis scaled by a power of two (an exact affine map).
std::vector<vis_test::Pts<4>> scaled_axes(std::vector<vis_test::Pts<4>> faces) {
  int e[4];
  for (std::size_t i = 0; i < 4; ++i) {
    double m = 0;
    for (const auto& f : faces)
      for (const auto& p : f) m = std::fmax(m, std::fabs(p[i]));
    std::frexp(m, &e[i]);
  }
  for (auto& f : faces)
    for (auto& p : f)
      for (std::size_t i = 0; i < 4; ++i) p[i] = std::ldexp(p[i], -e[i]);
  return faces;
}

template <class K>
void full_everywhere(const vis_test::Pts<4>& a, const vis_test::Pts<4>& b,
                     const std::vector<vis_test::Pts<4>>& occ) {
  for (const BuildOptions& o : all_options()) {
    INFO("kernel " << K::name << ", cull " << o.cull << " skip_uncut " << o.skip_uncut << " prune "
                   << o.prune);
    CHECK(answer_with<K, 4>(a, b, occ, o) == Visibility::Full);
  }
  CHECK(visibility<K, 4>(a, b, occ).visibility == Visibility::Full);
}

}  // namespace

// nvis-fuzz --seed 19 --dim 5 --case 52 --visibility only: two 4-faces
// with points nudged by 2^-28 of their size, frame 2^-41 .. 2^106, and no
// occluder, were undecided in both kernels; `full` by definition.
TEST_CASE("fuzz found: an n = 5 scene without occluders is full, not undecided") {
  const vis_test::Pts<5> a = {{-0x1p+23, 0x1p+61, 0x1.4p-17, 0x1.8p+34, 0x1.8p-40},
                              {0x0p+0, 0x1p+60, -0x1p-17, 0x1p+34, -0x1.ffffffep-41},
                              {0x0p+0, 0x1p+60, -0x1p-17, 0x1p+34, -0x1p-40},
                              {-0x1.9e0517354104p+66, 0x1.5e83c087bfeap+106, -0x1.6d5ae317ee59p+27,
                               -0x1.6be458aabd54p+79, -0x1.cffc4c203dfbp+4},
                              {0x1.8p+24, 0x1p+61, -0x1.cp-17, -0x1.8p+34, -0x1p-39}};
  const vis_test::Pts<5> b = {{0x1.4p+24, -0x1p+60, 0x1.2p-16, -0x1.4p+35, -0x1p-41},
                              {0x1.cp+24, -0x1p+61, 0x0p+0, -0x1.8p+35, -0x1.7ffffff8p-39},
                              {0x1.cp+24, -0x1p+61, 0x0p+0, -0x1.8p+35, -0x1.8p-39},
                              {-0x1.9e0517354094p+66, 0x1.5e83c087bfdep+106, -0x1.6d5ae317ee49p+27,
                               -0x1.6be458aabd74p+79, -0x1.cffc4c203e1bp+4},
                              {0x1.ap+25, -0x1p+60, -0x1.8p-18, -0x1.6p+36, -0x1p-38}};
  CHECK(answer_with<Filtered, 5>(a, b, {}, BuildOptions{}) == Visibility::Full);
  CHECK(answer_with<Exact, 5>(a, b, {}, BuildOptions{}) == Visibility::Full);
  CHECK(visibility<Filtered, 5>(a, b, {}).visibility == Visibility::Full);
  CHECK(visibility<Exact, 5>(a, b, {}).visibility == Visibility::Full);
}

// The fast part (also under the sanitizers): the query from scratch and
// the default tree, with the oracle's segments.
TEST_CASE("fuzz found: an unoccluded n = 4 scene is full, not undecided") {
  using namespace case133;
  const std::vector<vis_test::Pts<4>> occ{O0, O1};
  const auto rs = nvis::oracle::make_rat_scene(A, B, occ);
  REQUIRE(rs);
  std::mt19937_64 rng(133);
  const auto samples = nvis::oracle::sample_segments(*rs, 300, rng);
  CHECK(samples.blocked == 0);
  CHECK(samples.clear > 0);
  CHECK(visibility<Filtered, 4>(A, B, occ).visibility == Visibility::Full);
  CHECK(visibility<Filtered, 4>(A, B, {}).visibility == Visibility::Full);
  CHECK(answer_with<Filtered, 4>(A, B, occ, BuildOptions{}) == Visibility::Full);
}

TEST_CASE("fuzz found: the unoccluded n = 4 scene is full under every option, scaled too", "[slow]") {
  using namespace case133;
  const auto s = scaled_axes({A, B, O0, O1});
  for (const auto& [a, b, occ] : {std::tuple{A, B, std::vector<vis_test::Pts<4>>{O0, O1}},
                                  std::tuple{A, B, std::vector<vis_test::Pts<4>>{}},
                                  std::tuple{s[0], s[1], std::vector<vis_test::Pts<4>>{s[2], s[3]}}}) {
    INFO(occ.size() << " occluders");
    full_everywhere<Filtered>(a, b, occ);
    full_everywhere<Exact>(a, b, occ);
  }
}
