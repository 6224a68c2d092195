// The Filtered kernel's own interval products (interval.hpp): `scaled` and
// `times_positive` must give exactly CGAL's product, the tightest enclosure
// under upward rounding, on ends of every sign, zeros, infinities and
// subnormal results; and the batch combine of a split's cut vertices must
// give what one combine per vertex gives. NVIS_SEED sets the seed
// (printed), NVIS_CHECK_CASES the products tried (default 200,000).
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <vector>

#include "cases_ran.hpp"
#include "nvis/kernels/kernels.hpp"
#include "nvis/testing/inputs.hpp"

using namespace nvis;

namespace {

bool same(const Interval& a, const Interval& b) {
  return a.inf() == b.inf() && a.sup() == b.sup();
}

// A random double of random sign and magnitude 2^-1070 .. 2^60, or a zero.
double any_double(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> m(0.5, 1);
  std::uniform_int_distribution<int> e(-1070, 60), pick(0, 9);
  if (pick(rng) == 0) return 0;
  const double x = std::ldexp(m(rng), e(rng));
  return pick(rng) < 5 ? x : -x;
}

Interval any_interval(std::mt19937_64& rng) {
  double a = any_double(rng), b = any_double(rng);
  std::uniform_int_distribution<int> pick(0, 9);
  if (pick(rng) == 0) b = a;  // a point
  if (pick(rng) == 0) b = std::numeric_limits<double>::infinity();
  if (pick(rng) == 0) a = -std::numeric_limits<double>::infinity();
  if (a > b) std::swap(a, b);
  return Interval(a, b);
}

}  // namespace

TEST_CASE("scaled and times_positive give CGAL's products exactly") {
  const std::uint64_t seed = gen::env_u64("NVIS_SEED", 20261217);
  const std::uint64_t cases = gen::env_u64("NVIS_CHECK_CASES", 200000);
  std::printf("test_interval: NVIS_SEED=%llu\n", static_cast<unsigned long long>(seed));
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<int> k(-1074, 1000);
  RoundingGuard guard;
  std::size_t products = 0;
  for (std::uint64_t i = 0; i < cases; ++i) {
    const Interval x = any_interval(rng);
    const double s = std::ldexp(1.0, k(rng));
    REQUIRE(same(scaled(x, s), x * s));
    double lo = std::fabs(any_double(rng)), hi = std::fabs(any_double(rng));
    if (lo > hi) std::swap(lo, hi);
    if (!(lo > 0)) continue;
    const Interval p(lo, hi);
    INFO("p = [" << p.inf() << ", " << p.sup() << "], x = [" << x.inf() << ", " << x.sup() << "]");
    REQUIRE(same(times_positive(p, x), p * x));
    ++products;
  }
  nvis_test::require_ran(products, "times_positive");
}

TEST_CASE("combine_all gives each cut vertex what combine gives, told its row of the table") {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  const auto vec = [&] {
    std::array<double, 6> x;
    for (auto& c : x) c = u(rng);
    return Filtered::make_vec<6>([x](auto tag) {
      using T = typename decltype(tag)::type;
      std::array<T, 6> out;
      for (std::size_t i = 0; i < 6; ++i) out[i] = T(x[i]);
      return out;
    });
  };
  const auto h = vec();
  std::vector<FilteredVec<6>> pos, neg;
  while (pos.size() < 20 || neg.size() < 20) {
    auto v = vec();
    (Filtered::sign_dot<6>(h, v) == Sign::Positive ? pos : neg).push_back(std::move(v));
  }
  auto table = std::make_shared<SupportTable<6>>();
  table->witness.assign(20, 0);
  const auto ends = [&](std::size_t c) {
    return std::pair<const FilteredVec<6>&, const FilteredVec<6>&>(pos[c], neg[c]);
  };
  const auto all = Filtered::combine_all<6>(h, 20, ends, table);
  REQUIRE(all.size() == 20);
  for (std::size_t c = 0; c < 20; ++c) {
    const auto one = Filtered::combine<6>(h, pos[c], neg[c]);
    for (std::size_t i = 0; i < 6; ++i) REQUIRE(same(all[c].iv[i], one.iv[i]));
    REQUIRE(all[c].exact() == one.exact());
    REQUIRE(all[c].exact() == Exact::combine<6>(h.exact(), pos[c].exact(), neg[c].exact()));
    REQUIRE(Filtered::sign_dot<6>(h, all[c]) == Sign::Zero);
  }
}
