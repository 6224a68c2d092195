// Failures found by the fuzz harness (fuzz/, docs/fuzzing.md), reduced to
// the smallest input that shows them and kept as named tests.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "nvis/geometry/line_space.hpp"
#include "nvis/instances.hpp"
#include "nvis/kernels/kernels.hpp"
#include "nvis/polytope/minimal_polytope.hpp"
#include "nvis/testing/error_rule.hpp"

namespace {

using nvis::Exact;
using nvis::Filtered;
using nvis::HPoint;
using nvis::Point;

// minimal_polytope/n4, nvis-fuzz --seed 1 --dim 4 --case 28: two
// tetrahedra of small dyadic points sharing the vertex (2, 1, -2, 2), a
// boundary pair whose cone is not pointed (two pointed pieces).
const std::vector<Point<4>> kSharedVertexA{{2, 1, -2, 2}, {-1, 3, -7, -4}, {-1, 1, -1, 2}, {7, 0, 7, 5}};
const std::vector<Point<4>> kSharedVertexB{
    {1.25, 1.5, -3.25, 0.5}, {2, 1, -2, 2}, {9, -0.25, 9, 5.75}, {-7, 2, 8, -4}};

template <class K>
std::vector<nvis::ExactVector<10>> sorted_vertices(const nvis::LineCone<K, 4>& c) {
  std::vector<nvis::ExactVector<10>> v;
  for (const auto& x : c.vertices()) v.push_back(K::exact(x));
  std::sort(v.begin(), v.end());
  return v;
}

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

TEST_CASE("fuzz regression: shared-vertex tetrahedra, Filtered's minimal polytope is Exact's") {
  const auto a = nvis::make_face<Exact, 4>(kSharedVertexA), b = nvis::make_face<Exact, 4>(kSharedVertexB);
  const auto e = nvis::minimal_polytope<Exact, 4>(a, b);
  const auto f = nvis::minimal_polytope<Filtered, 4>(a, b);
  REQUIRE(e.configuration == nvis::Configuration::Boundary);
  REQUIRE(f.configuration == e.configuration);
  const auto ec = e.polytopes();
  const auto fc = f.polytopes();
  REQUIRE(ec.size() == 2);
  REQUIRE(fc.size() == ec.size());
  for (std::size_t i = 0; i < ec.size(); ++i) {
    CHECK(ec[i].num_facets() == fc[i].num_facets());
    CHECK(sorted_vertices<Exact>(ec[i]) == sorted_vertices<Filtered>(fc[i]));
  }
}

// On the same input Double's minimal_polytope did not return within minutes:
// its cone of the generators had 88 facets (Exact: 9), and pointed_pieces
// intersected those with the fan half-spaces by a double description, whose
// rays Double's inconsistent signs grew to tens of thousands. The parts are
// now hulls of the projected generators and the fan rays. Double may answer
// wrongly but must terminate quickly; here it answers: the points are small
// dyadic numbers, so the configuration's signs and the lines a_i ^ b_j are
// exact in doubles, and it finds Exact's configuration and the same two
// pointed parts (their facets rounded: more of them than Exact's).
TEST_CASE("fuzz regression: Double's minimal_polytope terminates on shared-vertex tetrahedra") {
  const auto a = nvis::make_face<Exact, 4>(kSharedVertexA), b = nvis::make_face<Exact, 4>(kSharedVertexB);
  const auto d = nvis::minimal_polytope<nvis::Double, 4>(a, b);
  CHECK(d.configuration == nvis::Configuration::Boundary);
  REQUIRE(d.pairs.size() == 1);
  CHECK(d.pairs[0].size() == 2);
}

// The ASan/UBSan (Debug) run of nvis-fuzz tripped CGAL's assertion that an
// interval is multiplied by a finite double: normalizing a vector whose
// largest coordinate is subnormal computed the factor 2^-e = +inf.
TEST_CASE("fuzz regression: Filtered vectors with subnormal coordinates normalize to finite intervals") {
  const auto v = nvis::Filtered::make_vec<3>([](auto tag) {
    using T = typename decltype(tag)::type;
    return std::array<T, 3>{T(0x1p-1070), T(-0x1p-1072), T(0)};
  });
  for (const auto& x : v.iv) {
    CHECK(std::isfinite(x.inf()));
    CHECK(std::isfinite(x.sup()));
  }
  CHECK(nvis::Filtered::sign_dot(v, v) == nvis::Sign::Positive);
}

// minimal_polytope/n5, nvis-fuzz --seed 7 --dim 5 --case 0 --double-polytopes
// on: two 4-simplices of dyadic points whose coordinates range over 2^-23 ..
// 2^54. Exact's cones are small and built in milliseconds; Double's rounded
// signs saw a perturbed cone in general position, whose double description
// passed 287,000 rays at its 30th generator and ran for hours, within the
// Upper-Bound cap. A floating kernel now stops at a fixed ray cap with an
// error that names it. About 1.5 s in Release (the caps' last steps), so it is
// left out of the sanitizer run.
TEST_CASE("fuzz regression: Double's n = 5 minimal_polytope stops at the floating ray cap", "[slow]") {
  const std::vector<Point<5>> a{{-0x1.cp+31, -0x1.8p-20, 0x1p+39, 0x1p+52, -0x1.cp+32},
                                {0x1p+30, 0x1p-19, -0x1.8p+37, -0x1p+52, 0x1p+30},
                                {0x1p+30, 0x1.cp-20, -0x1p+39, 0x1.8p+54, -0x1.cp+32},
                                {0x1p+32, 0x0p+0, 0x1p+39, 0x0p+0, 0x1.4p+32},
                                {0x0p+0, 0x1.8p-21, 0x1.8p+37, 0x1p+52, 0x1.8p+31}};
  const std::vector<Point<5>> b{{0x1.cp+30, 0x1.ep-20, 0x1p+35, 0x1p+52, 0x1p+33},
                                {0x1p+29, -0x1p-22, 0x1.b8p+38, 0x1.cp+51, 0x1.8p+30},
                                {0x1p+32, -0x1p-23, 0x1.6p+38, 0x1.cp+53, 0x1p+30},
                                {-0x1p+32, 0x0p+0, 0x1p+36, 0x1.cp+54, -0x1p+31},
                                {-0x1p+29, 0x1.8p-21, 0x1p+38, -0x1.8p+53, -0x1p+32}};
  const auto fa = nvis::make_face<Exact, 5>(a), fb = nvis::make_face<Exact, 5>(b);
  const auto e = nvis::minimal_polytope<Exact, 5>(fa, fb);
  const auto f = nvis::minimal_polytope<Filtered, 5>(fa, fb);
  REQUIRE(f.configuration == e.configuration);
  REQUIRE(f.polytopes().size() == e.polytopes().size());
  for (std::size_t i = 0; i < e.polytopes().size(); ++i) {
    CHECK(e.polytopes()[i].num_facets() < 1000);
    CHECK(f.polytopes()[i].num_facets() == e.polytopes()[i].num_facets());
  }
  // The cap of 2^28 adjacency tests stops it, with the rule that names it.
  CHECK(nvis_test::rule_of([&] { nvis::minimal_polytope<nvis::Double, 5>(fa, fb); }) ==
        "cone.floating_limit");
}
