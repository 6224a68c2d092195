// The Grassmann algebra against the paper's worked examples and theorems.
#include <catch2/catch.hpp>

#include <random>

#include "nvis/algebra/products.hpp"
#include "nvis/geometry/line_space.hpp"

using namespace nvis;

namespace {

template <std::size_t N>
KVector<N, 2, long long> random_bivector(std::mt19937& rng) {
  std::uniform_int_distribution<int> d(-9, 9);
  KVector<N, 2, long long> b;
  for (auto& x : b.c) x = d(rng);
  return b;
}

template <std::size_t N>
void check_theorem2(std::mt19937& rng) {
  for (int t = 0; t < 200; ++t) {
    const auto a = random_bivector<N>(rng), b = random_bivector<N>(rng);
    const auto lhs = wedge(a, dual(b));
    REQUIRE(pseudoscalar_coordinate(lhs) == -inner(a, b));
    REQUIRE(pseudoscalar_coordinate(lhs) == left_contraction(a, b).c[0]);
  }
}

}  // namespace

TEST_CASE("Example 1: the 2-D line through (1,0,1) and (2,1,1)") {
  const Vector<3, long long> a{{1, 0, 1}}, b{{2, 1, 1}};
  const auto l = wedge(a, b);
  // (e0 + e2) ^ (2 e0 + e1 + e2) = e0^e1 - e1^e2 + e2^e0. The paper prints
  // (1, -1, -1) in the basis (e0^e1, e1^e2, e2^e0); expanding by hand gives
  // +1 on e2^e0, so the printed third coordinate has a sign erratum
  // (docs/paper-errata.md). Our basis is lexicographic (e0^e1, e0^e2, e1^e2).
  REQUIRE(l.c[0] == 1);    // e0^e1
  REQUIRE(l.c[2] == -1);   // e1^e2
  REQUIRE(-l.c[1] == 1);   // e2^e0 = -(e0^e2)
}

TEST_CASE("Theorem 2: L1 ^ delta(L2) is the inner product, for any bivectors") {
  std::mt19937 rng(2);
  check_theorem2<3>(rng);
  check_theorem2<4>(rng);
  check_theorem2<5>(rng);
  check_theorem2<6>(rng);
}
