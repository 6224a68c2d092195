// visible_region: the part of A seen from a point p of
// B. Its fraction must agree with a Monte-Carlo estimate from exact
// point-to-point segment tests within sampling error, in n = 2..5; Filtered
// and Exact print the same answer.
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "cases_ran.hpp"
#include "nvis/instances.hpp"
#include "nvis/kernels/kernels.hpp"
#include "nvis/testing/error_rule.hpp"
#include "nvis/testing/visibility_scenes.hpp"
#include "nvis/visibility/region/region.hpp"
#include "nvis/visibility/tree/build.hpp"

using namespace nvis;
using vis_test::Pts;

namespace {

// A uniform point of the convex hull of a box (all corners) or a simplex
// (n points) lying in x_(n-1) = const.
template <std::size_t n>
Point<n> uniform_in(const Pts<n>& f, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0, 1);
  Point<n> p{};
  if (f.size() == (std::size_t{1} << (n - 1)) && n <= 3) {
    p = f.front();
    for (std::size_t i = 0; i + 1 < n; ++i) p[i] = f.front()[i] + u(rng) * (f.back()[i] - f.front()[i]);
    return p;
  }
  std::vector<double> w(f.size());
  double t = 0;
  for (auto& x : w) t += (x = -std::log(1 - u(rng)));  // Dirichlet(1, ..., 1)
  for (std::size_t i = 0; i < f.size(); ++i)
    for (std::size_t k = 0; k < n; ++k) p[k] += f[i][k] * (w[i] / t);
  p[n - 1] = f.front()[n - 1];  // the faces lie in x_(n-1) = const; keep p exactly there
  return p;
}

template <class K, std::size_t n>
void fractions_match_sampling(const Pts<n>& a, const Pts<n>& b, const std::vector<Pts<n>>& occ,
                              std::size_t points, std::size_t samples, std::uint64_t seed) {
  const auto s = build_visibility<K, n>(a, b, occ);
  const RegionQuery<K, n> q(s);
  std::mt19937_64 rng(seed);
  double spread = 0;
  for (std::size_t i = 0; i < points; ++i) {
    const Point<n> p = uniform_in<n>(b, rng);
    const auto r = q.query(p);
    std::size_t seen = 0, counted = 0;
    for (std::size_t j = 0; j < samples; ++j) {
      const int v = vis_test::judge<Exact, n>(uniform_in<n>(a, rng), p, s.occluders);
      if (v < 0) continue;
      ++counted;
      seen += v == 0;
    }
    nvis_test::require_ran(counted, "Monte-Carlo samples");
    const double est = static_cast<double>(seen) / static_cast<double>(counted);
    const double sigma =
        std::sqrt(std::max(r.fraction * (1 - r.fraction), 1e-4) / static_cast<double>(counted));
    INFO("n = " << n << ", point " << i << ": exact " << r.fraction << ", sampled " << est);
    CHECK(std::fabs(r.fraction - est) <= 5 * sigma + 1.0 / static_cast<double>(counted));
    CHECK(r.fraction >= 0);
    CHECK(r.fraction <= 1 + 1e-12);
    CHECK(r.regions.empty() == (r.fraction == 0));
    spread += std::fabs(r.fraction - 0.5);
  }
  CHECK(spread < 0.5 * static_cast<double>(points));  // not all trivially 0 or 1
}

}  // namespace

TEST_CASE("no occluder: all of A is seen") {
  const Pts<3> A = vis_test::slab_face<3>(0, 1, 0), B = vis_test::slab_face<3>(0, 1, 1);
  const auto s = build_visibility<Filtered, 3>(A, B, {});
  const auto r = visible_region(s, Point<3>{0.3, 0.7, 1});
  CHECK(r.fraction == Approx(1).epsilon(1e-12));
  CHECK(r.volume == Approx(1).epsilon(1e-12));
  REQUIRE(r.regions.size() == 1);
  REQUIRE(r.regions[0].size() == 4);
  // In cyclic order: consecutive vertices differ in one coordinate.
  for (std::size_t i = 0; i < 4; ++i) {
    const auto& u = r.regions[0][i];
    const auto& w = r.regions[0][(i + 1) % 4];
    CHECK(((u[0] != w[0]) + (u[1] != w[1])) == 1);
  }
}

TEST_CASE("a half-plane occluder hides an exactly known part") {
  // Occluder x >= 0.5 at height 0.5; from p = (0.2, 0.5, 1) the segment to
  // x in A crosses height 0.5 at (x + p)/2, hidden iff x_0 >= 0.8.
  const Pts<3> A = vis_test::slab_face<3>(0, 1, 0), B = vis_test::slab_face<3>(0, 1, 1);
  const Pts<3> O = {{0.5, -3, 0.5}, {3, -3, 0.5}, {3, 3, 0.5}, {0.5, 3, 0.5}};
  const auto s = build_visibility<Exact, 3>(A, B, {O});
  const auto r = visible_region(s, Point<3>{0.2, 0.5, 1});
  CHECK(r.fraction == Approx(0.8).epsilon(1e-12));
  const auto f = build_visibility<Filtered, 3>(A, B, {O});
  CHECK(visible_region(f, Point<3>{0.2, 0.5, 1}).fraction == Approx(0.8).epsilon(1e-12));
}

namespace {

// The box [0.5, 4] x [-4, 4]^(n-2) at height 0.5: the half-space x_0 >= 0.5
// across the whole shaft.
template <std::size_t n>
Pts<n> half_space_occluder() {
  Pts<n> out{Point<n>{}};
  for (std::size_t i = 0; i + 1 < n; ++i) {
    Pts<n> next;
    for (auto p : out)
      for (double x : {i == 0 ? 0.5 : -4.0, 4.0}) {
        p[i] = x;
        next.push_back(p);
      }
    out = next;
  }
  for (auto& p : out) p[n - 1] = 0.5;
  return out;
}

// From p = (0.2, .., 0.2, 1) the segment to x of A crosses height 0.5 at
// (x + p)/2, hidden iff x_0 >= 0.8. A is the unit box (seen: 0.8 of it) or,
// for n >= 4, the simplex with legs L = n - 1 (seen: 1 - ((L - 0.8)/L)^(n-1)).
template <class K, std::size_t n>
void known_fraction() {
  INFO("n = " << n << ", kernel " << K::name);
  const Pts<n> A = vis_test::slab_face<n>(0, 1, 0), B = vis_test::slab_face<n>(0, 1, 1);
  Point<n> p;
  p.fill(0.2);
  p[n - 1] = 1;
  const double L = n - 1;
  const double expected = n <= 3 ? 0.8 : 1 - std::pow((L - 0.8) / L, static_cast<double>(n - 1));
  const auto s = build_visibility<K, n>(A, B, {half_space_occluder<n>()});
  CHECK(visible_region(s, p, true).fraction == Approx(expected).epsilon(1e-12));
}

// An occluder with a vertex at p lies in a hyperplane through p, so the
// open segments from p to A meet it in a set of measure zero: it hides
// nothing (PROTOCOL.md: X is seen when the open segment PX misses every
// occluder). Its boundary flats through p vanish on every line through p,
// the degenerate branch of region.hpp. Regression: that branch decided them
// for p moved towards B's centroid, the limit of the region from points of
// B near p, where the occluder does hide a part of A (0.58 of A was seen in
// n = 3 instead of all of it).
template <class K, std::size_t n>
void touching_hides_nothing() {
  INFO("n = " << n << ", kernel " << K::name);
  const Pts<n> A = vis_test::slab_face<n>(0, 1, 0), B = vis_test::slab_face<n>(0, 1, 1);
  Point<n> p;
  p.fill(0.2);
  p[n - 1] = 1;
  Pts<n> touching{p};
  for (std::size_t i = 0; i + 1 < n; ++i) {
    Point<n> v = p;
    v[i] += 0.3;
    v[n - 1] -= 0.5;
    touching.push_back(v);
  }
  CHECK(visible_region(build_visibility<K, n>(A, B, {touching}), p, true).fraction ==
        Approx(1).epsilon(1e-12));
  const auto both = build_visibility<K, n>(A, B, {half_space_occluder<n>(), touching});
  const auto alone = build_visibility<K, n>(A, B, {half_space_occluder<n>()});
  CHECK(visible_region(both, p, true).fraction ==
        Approx(visible_region(alone, p, true).fraction).epsilon(1e-12));
}

}  // namespace

TEST_CASE("exactly known fractions in every n") {
  known_fraction<Filtered, 2>();
  known_fraction<Exact, 2>();
  known_fraction<Filtered, 3>();
  known_fraction<Exact, 3>();
  known_fraction<Filtered, 4>();
  known_fraction<Filtered, 5>();
}

TEST_CASE("an occluder with a vertex at the point hides nothing from it", "[slow]") {
  touching_hides_nothing<Filtered, 2>();
  touching_hides_nothing<Exact, 3>();
  touching_hides_nothing<Filtered, 4>();
  touching_hides_nothing<Filtered, 5>();
}

TEST_CASE("points off B are an error") {
  const Pts<3> A = vis_test::slab_face<3>(0, 1, 0), B = vis_test::slab_face<3>(0, 1, 1);
  const auto s = build_visibility<Filtered, 3>(A, B, {});
  try {
    visible_region(s, Point<3>{0.5, 0.5, 0.9});
    FAIL("no error");
  } catch (const Error& e) {
    CHECK(e.rule() == "point.not_on_face");
  }
  // In B's plane but outside B: the same rule.
  CHECK(nvis_test::rule_of([&] { visible_region(s, Point<3>{2, 0.5, 1}); }) == "point.not_on_face");
}

TEST_CASE("fractions agree with Monte-Carlo estimates, n = 2..5") {
  const std::size_t samples = vis_test::env_samples(400);
  fractions_match_sampling<Filtered, 2>(
      vis_test::slab_face<2>(0, 1, 0), vis_test::slab_face<2>(0, 1, 1),
      {vis_test::slab_face<2>(0.3, 0.5, 0.5), vis_test::slab_face<2>(0.45, 0.9, 0.7)}, 6, samples, 11);
  fractions_match_sampling<Filtered, 3>(vis_test::slab_face<3>(0, 1, 0), vis_test::slab_face<3>(0, 1, 1),
                                        {vis_test::slab_face<3>(0.2, 0.6, 0.4),
                                         vis_test::slab_face<3>(0.5, 0.9, 0.6),
                                         {{0.5, -1, 0.2}, {0.5, 2, 0.2}, {0.5, 2, 0.8}, {0.5, -1, 0.8}}},
                                        6, samples, 12);
  fractions_match_sampling<Exact, 3>(vis_test::slab_face<3>(0, 1, 0), vis_test::slab_face<3>(0, 1, 1),
                                     {vis_test::slab_face<3>(0.2, 0.6, 0.4)}, 3, samples, 13);
  fractions_match_sampling<Filtered, 4>(vis_test::slab_face<4>(0, 1, 0), vis_test::slab_face<4>(0, 1, 1),
                                        {vis_test::slab_face<4>(0.2, 0.8, 0.5)}, 4, samples, 14);
  fractions_match_sampling<Filtered, 5>(vis_test::slab_face<5>(0, 1, 0), vis_test::slab_face<5>(0, 1, 1),
                                        {vis_test::slab_face<5>(0.0, 0.8, 0.5)}, 3, samples, 15);
}

TEST_CASE("Filtered and Exact give identical regions with canonical rounding") {
  const Pts<3> A = vis_test::slab_face<3>(0, 1, 0), B = vis_test::slab_face<3>(0.25, 1.5, 1);
  const std::vector<Pts<3>> occ = {vis_test::slab_face<3>(0.2, 0.6, 0.4),
                                   vis_test::slab_face<3>(0.5, 0.9, 0.6)};
  const auto f = build_visibility<Filtered, 3>(A, B, occ);
  const auto e = build_visibility<Exact, 3>(A, B, occ);
  std::mt19937_64 rng(5);
  for (int i = 0; i < 10; ++i) {
    const Point<3> p = uniform_in<3>(B, rng);
    const auto rf = visible_region(f, p, true), re = visible_region(e, p, true);
    CHECK(rf.fraction == re.fraction);
    CHECK(rf.regions == re.regions);
  }
}
