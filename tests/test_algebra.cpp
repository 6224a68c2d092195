// The Grassmann algebra against the paper's worked examples and theorems.
#include <catch2/catch.hpp>
#include <random>

#include "nvis/algebra/products.hpp"
#include "nvis/geometry/line_space.hpp"
#include "nvis/testing/rational.hpp"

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
  REQUIRE(l.c[0] == 1);   // e0^e1
  REQUIRE(l.c[2] == -1);  // e1^e2
  REQUIRE(-l.c[1] == 1);  // e2^e0 = -(e0^e2)
}

TEST_CASE("Theorem 2: L1 ^ delta(L2) is the inner product, for any bivectors") {
  std::mt19937 rng(2);
  check_theorem2<3>(rng);
  check_theorem2<4>(rng);
  check_theorem2<5>(rng);
  check_theorem2<6>(rng);
}

TEST_CASE("Example 2 and Exercise 1: Plucker coordinates are the bivector a ^ b") {
  const double xa = 1, ya = -2, za = 3, xb = 4, yb = 5, zb = -6;
  const Vector<4, long long> a{{1, -2, 3, 1}}, b{{4, 5, -6, 1}};
  const auto p = plucker(wedge(a, b));
  const std::array<long long, 6> expected{
      static_cast<long long>(xb - xa),           static_cast<long long>(yb - ya),
      static_cast<long long>(zb - za),           static_cast<long long>(ya * zb - yb * za),
      static_cast<long long>(za * xb - zb * xa), static_cast<long long>(xa * yb - xb * ya)};
  REQUIRE(p == expected);
}

TEST_CASE("Exercise 3: the Plucker relation is the exterior product of the two lines") {
  std::mt19937 rng(3);
  for (int t = 0; t < 200; ++t) {
    const auto l1 = random_bivector<4>(rng), l2 = random_bivector<4>(rng);
    const long long relation = plucker_product(plucker(l1), plucker(l2));
    const long long w = pseudoscalar_coordinate(wedge(l1, l2));
    // The paper's relation is L1 ^ L2 up to one fixed sign.
    REQUIRE(relation == -w);
  }
}

namespace {

template <std::size_t N>
Vector<N, long long> random_vector(std::mt19937& rng) {
  std::uniform_int_distribution<int> d(-9, 9);
  Vector<N, long long> v;
  for (auto& x : v.c) x = d(rng);
  return v;
}

// The rank of the antisymmetric matrix (m_ij) of a bivector, in exact
// rationals (testing/rational.hpp): a blade a ^ b has the matrix
// a b^T - b a^T, of rank 2 (0 when a ^ b = 0), and a bivector of rank 2 is a
// blade. is_decomposable tests M ^ M = 0 (Theorem 1), so this is an
// independent reference for it.
template <std::size_t N>
std::size_t bivector_rank(const Bivector<N, long long>& m) {
  nvis::oracle::RatMatrix a(N, nvis::oracle::RatVec(N, 0));
  for (std::size_t i = 0; i < N; ++i)
    for (std::size_t j = i + 1; j < N; ++j) {
      const long long x = m.c[blade_index<N, 2>((1u << i) | (1u << j))];
      a[i][j] = static_cast<long>(x);
      a[j][i] = static_cast<long>(-x);
    }
  return nvis::oracle::rank(a, N);
}

template <std::size_t N>
void check_theorem1(std::mt19937& rng) {
  std::size_t not_blades = 0;
  for (int t = 0; t < 100; ++t) {
    const auto l = wedge(random_vector<N>(rng), random_vector<N>(rng));
    REQUIRE(bivector_rank<N>(l) <= 2);
    REQUIRE(is_decomposable(l));  // a ^ b is a blade
    // The sum of two blades spanning independent planes is not, once N >= 4;
    // a random sum of two blades almost never is one.
    if constexpr (N >= 4) {
      const auto m = l + wedge(random_vector<N>(rng), random_vector<N>(rng));
      const bool blade = bivector_rank<N>(m) <= 2;
      REQUIRE(is_decomposable(m) == blade);
      not_blades += blade ? 0 : 1;
      const Bivector<N, long long> e01 = [] {
        Bivector<N, long long> b;
        b.c[0] = 1;  // e0^e1
        return b;
      }();
      const Bivector<N, long long> e23 = [] {
        Bivector<N, long long> b;
        b.c[blade_index<N, 2>(0b1100)] = 1;  // e2^e3
        return b;
      }();
      REQUIRE(bivector_rank<N>(e01 + e23) == 4);
      REQUIRE_FALSE(is_decomposable(e01 + e23));
    }
  }
  // Both answers of is_decomposable were compared.
  if constexpr (N >= 4) REQUIRE(not_blades > 0);
}

}  // namespace

TEST_CASE("Theorem 1: a bivector is a line iff M ^ M = 0, both ways") {
  std::mt19937 rng(1);
  check_theorem1<3>(rng);
  check_theorem1<4>(rng);
  check_theorem1<5>(rng);
  check_theorem1<6>(rng);
}

TEST_CASE("Exercise 5: e0^e1 + e2^e3 is not a line of the 3-space") {
  Bivector<4, long long> m;  // blades e01 e02 e03 e12 e13 e23
  m.c[0] = 1;
  m.c[5] = 1;
  REQUIRE_FALSE(is_decomposable(m));
  REQUIRE(pseudoscalar_coordinate(wedge(m, m)) == 2);
  // It still defines a hyperplane of the line space (Theorem 2 holds for any
  // bivector): the lines it is orthogonal to are those meeting both e0^e1
  // and e2^e3.
  const Vector<4, long long> a{{1, 0, 0, 0}}, c{{0, 0, 1, 0}};
  REQUIRE(inner(m, wedge(a, c)) == 0);
}

TEST_CASE("duality: delta is an isomorphism, delta(l) ^ ... matches the pseudoscalar") {
  std::mt19937 rng(5);
  for (int t = 0; t < 50; ++t) {
    const auto l = random_bivector<5>(rng);
    const auto d = dual(l);
    bool nonzero = false;
    for (auto x : l.c) nonzero = nonzero || x != 0;
    bool dnonzero = false;
    for (auto x : d.c) dnonzero = dnonzero || x != 0;
    REQUIRE(nonzero == dnonzero);
    REQUIRE(pseudoscalar_coordinate(wedge(l, d)) == -inner(l, l));
  }
}

TEST_CASE("wedge_component is one component of the exterior product") {
  std::mt19937 rng(5);
  const auto check = [&rng]<std::size_t N>(std::integral_constant<std::size_t, N>) {
    for (int t = 0; t < 100; ++t) {
      const auto a = random_bivector<N>(rng), b = random_bivector<N>(rng);
      const auto w = wedge(a, b);
      for (std::size_t k = 0; k < w.c.size(); ++k) REQUIRE(wedge_component(a, b, k) == w.c[k]);
    }
  };
  check(std::integral_constant<std::size_t, 4>{});
  check(std::integral_constant<std::size_t, 5>{});
  check(std::integral_constant<std::size_t, 6>{});
}
