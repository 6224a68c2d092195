// The fuzz harness's point generators (fuzz/nvis_fuzz/gen_points.hpp) on
// numerators at the int64 limit, where a nudge once overflowed (signed
// overflow, found by UBSan in test_visibility_oracle's n = 2 fuzz scenes):
// a nudged point off the exact grid must say so, and the sanitizer run
// (this test is fast) must see no undefined behaviour. The reference is the
// grid's own rule, checked here in 128-bit arithmetic: a point is exact
// while every scaled numerator is below 2^52.
#include <catch2/catch.hpp>
#include <cstdint>
#include <limits>

#include "cases_ran.hpp"
#include "nvis_fuzz/gen_points.hpp"

namespace {

constexpr std::int64_t kMax = std::numeric_limits<std::int64_t>::max();

}  // namespace

// A numerator 2^(63 - j) scaled by 2^j wraps to INT64_MIN; a negative nudge
// of it then overflowed. Every j = 1 .. 60 with 100 seeds meets the scaling
// by 2^j (k is drawn in 1 .. 60) with each sign of the nudge.
TEST_CASE("a nudge of a point at the int64 limit stays defined and is flagged inexact") {
  std::size_t ran = 0;
  for (int j = 1; j <= 60; ++j)
    for (std::uint64_t seed = 0; seed < 100; ++seed) {
      nvis::fuzz::Source src(seed);
      nvis::fuzz::GridPoint<3> g;
      g.num.fill(std::int64_t{1} << (63 - j));
      g.num[2] = kMax;
      bool exact = true;
      const auto out = nvis::fuzz::nudged<3>(src, g, exact);
      INFO("j " << j << ", seed " << seed);
      CHECK_FALSE(exact);
      CHECK(out.shift > g.shift);
      ++ran;
    }
  nvis_test::require_ran(ran, "nudged points");
}

TEST_CASE(
    "a nudge is exact while the scaled numerators stay on the grid, and moves one coordinate by at most 3") {
  std::size_t ran = 0;
  for (std::uint64_t seed = 0; seed < 200; ++seed) {
    nvis::fuzz::Source src(seed);
    nvis::fuzz::GridPoint<2> g;
    g.num = {5, -7};
    bool exact = true;
    const auto out = nvis::fuzz::nudged<2>(src, g, exact);
    INFO("seed " << seed << ", shift " << out.shift);
    bool on_grid = true;
    int moved = 0;
    for (std::size_t i = 0; i < 2; ++i) {
      const __int128 scaled = static_cast<__int128>(g.num[i]) << (out.shift - g.shift);
      on_grid = on_grid && scaled < nvis::fuzz::kGridLimit && scaled > -nvis::fuzz::kGridLimit;
      const __int128 d = static_cast<__int128>(out.num[i]) - scaled;
      CHECK((d >= -3 && d <= 3));
      moved += d != 0;
    }
    CHECK(exact == on_grid);
    CHECK(moved <= 1);
    ++ran;
  }
  nvis_test::require_ran(ran, "nudged points");
}
