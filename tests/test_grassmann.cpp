// The two proofs of grassmann.hpp about an open cell of the line space:
// misses_grassmannian (no real line inside) and meets_grassmannian (real
// lines in a set of positive measure inside, n = 3: the Pluecker form takes
// both signs on a segment between two vertices). The segment test is checked
// against the form's extreme point on the segment, computed another way, and
// against samples of the segment; NVIS_SEED sets the seed (printed),
// NVIS_CHECK_CASES the segments tried (default 20,000).
#include <catch2/catch.hpp>
#include <cstdio>
#include <random>
#include <vector>

#include "cases_ran.hpp"
#include "nvis/kernels/kernels.hpp"
#include "nvis/testing/inputs.hpp"
#include "nvis/visibility/witness/grassmann.hpp"

using namespace nvis;

namespace {

using L = std::array<double, 6>;

mpz_class form(const ExactVector<6>& x, const ExactVector<6>& y) {
  return wedge(Bivector<4, mpz_class>(x), Bivector<4, mpz_class>(y)).c[0];
}

ExactVector<6> mix(const mpz_class& s, const ExactVector<6>& x, const mpz_class& t, const ExactVector<6>& y) {
  ExactVector<6> z;
  for (std::size_t i = 0; i < 6; ++i) z[i] = s * x[i] + t * y[i];
  return z;
}

// Does q take the sign `want` on [u, v]? From its values at the ends and at
// its one critical point t* = (q_u - b) / (q_u + q_v - 2b) when that lies
// in [0, 1].
bool reference(const ExactVector<6>& u, const ExactVector<6>& v, int want) {
  const mpz_class qu = form(u, u), qv = form(v, v), b = form(u, v);
  if (sgn(qu) == want || sgn(qv) == want) return true;
  mpz_class den = qu + qv - 2 * b, wu = qv - b, wv = qu - b;
  if (sgn(den) == 0) return false;  // q is linear along the segment
  if (sgn(den) < 0) {
    den = -den;
    wu = -wu;
    wv = -wv;
  }
  if (sgn(wu) < 0 || sgn(wv) < 0) return false;
  const ExactVector<6> e = mix(wu, u, wv, v);
  return sgn(form(e, e)) == want;
}

Sign sign_of(const mpz_class& x) {
  return static_cast<Sign>(sgn(x));
}

L small_line(std::mt19937_64& rng) {
  std::uniform_int_distribution<int> c(-4, 4);
  L x;
  for (auto& v : x) v = c(rng);
  return x;
}

template <class K>
LineCone<K, 3> hull_of(const std::vector<L>& gens) {
  std::vector<LineVec<K, 3>> v;
  for (const auto& g : gens) v.push_back(gen::kernel_vec<K, 6>(g));
  return LineCone<K, 3>::hull(v);
}

}  // namespace

TEST_CASE("the Pluecker form's sign on a segment: the discriminant test agrees with the critical point") {
  const std::uint64_t seed = gen::env_u64("NVIS_SEED", 20261218);
  const std::uint64_t cases = gen::env_u64("NVIS_CHECK_CASES", 20000);
  std::printf("test_grassmann: NVIS_SEED=%llu\n", static_cast<unsigned long long>(seed));
  std::mt19937_64 rng(seed);
  for (std::uint64_t c = 0; c < cases; ++c) {
    const L a = small_line(rng), b = small_line(rng);
    const ExactVector<6> u = gen::kernel_vec<Exact, 6>(a), v = gen::kernel_vec<Exact, 6>(b);
    const FilteredVec<6> fu = gen::kernel_vec<Filtered, 6>(a), fv = gen::kernel_vec<Filtered, 6>(b);
    const Sign qu = sign_of(form(u, u)), qv = sign_of(form(v, v));
    for (const Sign want : {Sign::Positive, Sign::Negative}) {
      INFO("case " << c << " want " << static_cast<int>(want));
      const bool claim = detail::takes_sign<Exact, 3>(u, v, qu, qv, want);
      REQUIRE(claim == reference(u, v, static_cast<int>(want)));
      REQUIRE(claim == detail::takes_sign<Filtered, 3>(fu, fv, qu, qv, want));
      for (int k = 0; k <= 16; ++k) {
        const ExactVector<6> x = mix(16 - k, u, k, v);
        if (sgn(form(x, x)) == static_cast<int>(want)) REQUIRE(claim);
      }
    }
  }
  nvis_test::require_ran(cases, "Pluecker form on segments");
}

TEST_CASE("meets_grassmannian proves cells real and never a cell on one side of the quadric") {
  // x0 = e01 + e23, and a cross-polytope of radius 1 around 8 x0: the form
  // is positive on all of it, so the cell holds no real line.
  const L x0{1, 0, 0, 0, 0, 1};
  std::vector<L> ball;
  for (std::size_t k = 0; k < 6; ++k)
    for (double s : {-1.0, 1.0}) {
      L g;
      for (std::size_t i = 0; i < 6; ++i) g[i] = 8 * x0[i] + (i == k ? s : 0);
      ball.push_back(g);
    }
  CHECK(misses_grassmannian<Exact, 3>(hull_of<Exact>(ball)));
  CHECK_FALSE(meets_grassmannian<Exact, 3>(hull_of<Exact>(ball)));
  CHECK_FALSE(meets_grassmannian<Filtered, 3>(hull_of<Filtered>(ball)));

  // One vertex where the form is negative: real lines inside.
  auto straddle = ball;
  straddle.push_back({8, 0, 0, 0, 0, -8});
  CHECK_FALSE(misses_grassmannian<Exact, 3>(hull_of<Exact>(straddle)));
  CHECK(meets_grassmannian<Exact, 3>(hull_of<Exact>(straddle)));
  CHECK(meets_grassmannian<Filtered, 3>(hull_of<Filtered>(straddle)));
}

TEST_CASE("meets_grassmannian finds a sign change inside an edge whose ends share a sign") {
  // u = e01 + e23 and v = -e01 - 4 e23: q is positive at both, but b(u, v)
  // is negative with b^2 > q(u) q(v), so q dips below zero between them.
  const L u{1, 0, 0, 0, 0, 1}, v{-1, 0, 0, 0, 0, -4};
  const ExactVector<6> eu = gen::kernel_vec<Exact, 6>(u), ev = gen::kernel_vec<Exact, 6>(v);
  REQUIRE(sgn(form(eu, eu)) > 0);
  REQUIRE(sgn(form(ev, ev)) > 0);
  std::vector<L> gens{u, v, {8, 1, 0, 0, 0, 8}, {8, 0, 1, 0, 0, 8}, {8, 0, 0, 1, 0, 8}, {8, 0, 0, 0, 1, 8}};
  for (const auto& g : gens)
    REQUIRE(sgn(form(gen::kernel_vec<Exact, 6>(g), gen::kernel_vec<Exact, 6>(g))) > 0);
  const auto cell = hull_of<Exact>(gens);
  REQUIRE(cell.num_vertices() == gens.size());
  CHECK(meets_grassmannian<Exact, 3>(cell));
  CHECK(meets_grassmannian<Filtered, 3>(hull_of<Filtered>(gens)));
}

TEST_CASE("every open cell of the 2-D line space holds real lines") {
  const auto cell =
      Cone<3, Exact>::hull({gen::kernel_vec<Exact, 3>({1, 0, 0}), gen::kernel_vec<Exact, 3>({0, 1, 0}),
                            gen::kernel_vec<Exact, 3>({0, 0, 1})});
  CHECK(meets_grassmannian<Exact, 2>(cell));
  CHECK_FALSE(misses_grassmannian<Exact, 2>(cell));
}
