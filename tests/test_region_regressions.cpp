// Regressions found by the visibility tests.
#include <catch2/catch.hpp>

#include "nvis/kernels/kernels.hpp"
#include "nvis/visibility/build.hpp"
#include "nvis/visibility/region.hpp"

using namespace nvis;

// In D = 2 two rays are adjacent with no common constraint
// (min_common = D - 2 = 0); AdjacencyTest's word-wise AND then kept the
// padding bits beyond the m rays, refused the pair, and the split of a 2-D
// cone lost its edge: n = 2 regions came out as single vertices of volume 0.
TEST_CASE("n = 2: the part of a segment seen past a half-line occluder", "[visibility][regression]") {
  const std::vector<Point<2>> a{{0, 0}, {1, 0}}, b{{0, 1}, {1, 1}};
  const std::vector<std::vector<Point<2>>> occ{{{0.5, 0.5}, {18, 0.5}}};
  // From p = (0.1, 1) the segment to x crosses y = 0.5 at (x + 0.1)/2:
  // hidden iff x >= 0.9.
  const auto r = visible_region(build_visibility<Filtered, 2>(a, b, occ), Point<2>{0.1, 1}, true);
  CHECK(r.fraction == Approx(0.9).epsilon(1e-12));
  REQUIRE(r.regions.size() == 1);
  CHECK(r.regions[0].size() == 2);
}
