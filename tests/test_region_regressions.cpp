// Regressions found by the visibility tests.
#include <catch2/catch.hpp>

#include "nvis/instances.hpp"
#include "nvis/kernels/kernels.hpp"
#include "nvis/visibility/region/face_chart.hpp"
#include "nvis/visibility/region/region.hpp"
#include "nvis/visibility/tree/build.hpp"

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

namespace {

Exact::Vec<3> exact_vec(double x, double y, double w) {
  return Exact::make_vec<3>([=](auto tag) {
    using T = typename decltype(tag)::type;
    return std::array<T, 3>{T(x), T(y), T(w)};
  });
}

}  // namespace

// Regression (nvis-fuzz --visibility only --seed 1 --dim 2, on a frame of
// scales 2^-1000 .. 2^960): the chart dropped the coordinate with the
// largest rounded |alpha_k|, and rounding after a common scaling flushed
// alpha_1 = 2^-1000 to zero beside alpha_2 = 2^100, so it dropped alpha_0,
// exactly zero: every point of H mapped to one ray and the hull of an
// occluder's ends threw cone.not_full_dimensional out of the pre-pass.
TEST_CASE("a face chart drops an exactly nonzero coordinate even when rounding flushes it", "[regression]") {
  const FaceChart<Exact, 2> chart(exact_vec(0, 0x1p-1000, 0x1p100));
  CHECK(chart.dropped() == 1);
  CHECK(chart.sign() == 1);
  const auto p = exact_vec(0, 0x1p100, -0x1p-1000), q = exact_vec(1, 0x1p100, -0x1p-1000);
  const auto r = chart.hull({p, q});
  CHECK(r.num_vertices() == 2);
}
