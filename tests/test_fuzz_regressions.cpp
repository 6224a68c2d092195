// Failures found by the fuzz harness (fuzz/, docs/fuzzing.md), reduced to
// the smallest input that shows them and kept as named tests.
#include <catch2/catch.hpp>

#include "nvis/geometry/line_space.hpp"
#include "nvis/kernels/kernels.hpp"

namespace {

using nvis::Exact;
using nvis::Filtered;
using nvis::HPoint;

}  // namespace

// vec_chain/n2, found by nvis-fuzz --seed 1 within 50 cases: Filtered::add
// summed the power-of-two-normalized intervals of its operands but the
// primitive integer vectors of their exact values, which are different
// positive multiples of the same rays; the interval then enclosed a different
// ray than the exact value, and a sign decided on the interval disagreed with
// Exact. Here a = (0, -3, 0) has interval (0, -0.75, 0) and exact (0, -1, 0),
// b = (0, 0, -1) has (0, 0, -0.5) and (0, 0, -1); h = (0, 1, -1) is
// orthogonal to the exact sum (0, -1, -1) but not to the interval sum.
TEST_CASE("fuzz regression: Filtered::add is the sum Exact::add makes") {
  const HPoint<2> o{0, 0, 1}, x3{3, 0, 1}, y1{0, 1, 1}, p{1, -1, 1};
  const auto fa = nvis::line_vec<Filtered, 2>(o, x3), fb = nvis::line_vec<Filtered, 2>(o, y1);
  const auto ea = nvis::line_vec<Exact, 2>(o, x3), eb = nvis::line_vec<Exact, 2>(o, y1);
  const auto fh = nvis::line_vec<Filtered, 2>(p, o);
  const auto eh = nvis::line_vec<Exact, 2>(p, o);
  const auto fs = Filtered::add<3>(fa, fb);
  const auto es = Exact::add<3>(ea, eb);
  REQUIRE(Exact::sign_dot<3>(eh, es) == nvis::Sign::Zero);
  CHECK(Filtered::sign_dot<3>(fh, fs) == nvis::Sign::Zero);
  CHECK(fs.exact() == es);
}
