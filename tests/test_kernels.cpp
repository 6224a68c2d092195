#include <catch2/catch.hpp>

#include "nvis/geometry/orientation.hpp"
#include "nvis/kernels/kernels.hpp"

using namespace nvis;

TEST_CASE("kernels agree on a simple orientation") {
  std::array<std::array<double, 3>, 3> rows{{{0, 0, 1}, {1, 0, 1}, {0, 1, 1}}};
  REQUIRE(orientation<Double, 3>(rows) == Sign::Positive);
  REQUIRE(orientation<Filtered, 3>(rows) == Sign::Positive);
  REQUIRE(orientation<Exact, 3>(rows) == Sign::Positive);
}

TEST_CASE("apply and sign_apply agree across kernels") {
  auto wedge2 = [](auto tag, const auto& a, const auto& b) {
    using T = typename decltype(tag)::type;
    std::array<T, 3> r;
    r[0] = a[0] * b[1] - a[1] * b[0];
    r[1] = a[0] * b[2] - a[2] * b[0];
    r[2] = a[1] * b[2] - a[2] * b[1];
    return r;
  };
  auto mk = [](double x, double y) {
    return [x, y](auto tag) {
      using T = typename decltype(tag)::type;
      return std::array<T, 3>{T(x), T(y), T(1)};
    };
  };
  const auto fa = Filtered::make_vec<3>(mk(1, 0)), fb = Filtered::make_vec<3>(mk(2, 1));
  const auto ea = Exact::make_vec<3>(mk(1, 0)), eb = Exact::make_vec<3>(mk(2, 1));
  const auto fl = Filtered::apply<3>(wedge2, fa, fb);
  const auto el = Exact::apply<3>(wedge2, ea, eb);
  REQUIRE(fl.exact() == el);
  REQUIRE(Filtered::sign_apply([](auto, const auto& v) { return v[1]; }, fl) == Sign::Negative);
}
