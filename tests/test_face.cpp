#include <catch2/catch.hpp>

#include "nvis/geometry/stabs.hpp"
#include "nvis/kernels/kernels.hpp"

using namespace nvis;

TEST_CASE("Exercise 4: triangle ABC and the lines PQ, RP, PR, QP") {
  const auto f = make_face<Filtered, 3>({{1, 0, 0}, {2, 1, 1}, {1, 0, 2}});
  REQUIRE(f.boundary.size() == 3);
  const Point<3> P{0, 1, 1}, Q{2, 0, 2}, R{4, 0, 4};
  INFO(to_string(stabs<Exact, 3>(P, Q, f)));
  INFO(to_string(stabs<Exact, 3>(R, P, f)));
  CHECK(stabs<Exact, 3>(P, Q, f) == stabs<Exact, 3>(Q, P, f));
}
