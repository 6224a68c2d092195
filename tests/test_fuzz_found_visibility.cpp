// Regressions found by the visibility generators of nvis-fuzz
// (fuzz/nvis_fuzz/check_visibility.hpp), reduced by hand.
#include <catch2/catch.hpp>
#include <cstddef>
#include <string>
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
