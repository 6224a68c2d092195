// Known open bugs found by the visibility tests, tagged [.][open] (hidden
// from the suite until fixed; run with `test_visibility_open "[open]"`).
#include <catch2/catch.hpp>

#include "nvis/kernels/kernels.hpp"
#include "nvis/visibility/build.hpp"
#include "nvis/visibility/region.hpp"

using namespace nvis;

// Since 2e14a08 (AdjacencyTest), n = 2 regions come out as single vertices
// with volume 0. In D = 2 two rays are adjacent with no common constraint
// (min_common = D - 2 = 0); with no common constraint the word-wise AND in
// AdjacencyTest::adjacent keeps all 64 bits of each word, including the
// padding bits beyond the m rays, so the pair is refused and the split of
// a 2-D cone loses its edge. The old test (a third ray on every common
// constraint) accepted it. tests/test_visible_region.cpp's n = 2 cases fail
// the same way. Masking the last word to the m rays' bits makes this pass
// (checked on a copy, not applied: adjacency.hpp is not this test's file).
TEST_CASE("n = 2: the part of a segment seen past a half-line occluder", "[.][open]") {
  const std::vector<Point<2>> a{{0, 0}, {1, 0}}, b{{0, 1}, {1, 1}};
  const std::vector<std::vector<Point<2>>> occ{{{0.5, 0.5}, {18, 0.5}}};
  // From p = (0.1, 1) the segment to x crosses y = 0.5 at (x + 0.1)/2:
  // hidden iff x >= 0.9.
  const auto r = visible_region(build_visibility<Filtered, 2>(a, b, occ), Point<2>{0.1, 1}, true);
  CHECK(r.fraction == Approx(0.9).epsilon(1e-12));
  REQUIRE(r.regions.size() == 1);
  CHECK(r.regions[0].size() == 2);
}
