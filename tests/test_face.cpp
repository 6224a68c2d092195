// Faces and Theorem 3, against an independent exact computation.
#include <gmpxx.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "nvis/geometry/stabs.hpp"
#include "nvis/kernels/kernels.hpp"

using namespace nvis;

namespace {

// Independent judge: solve P + t (Q - P) = sum l_i V_i, sum l_i = 1 exactly
// with rationals for a simplex face (n vertices), by Gaussian elimination on
// the (n+1) x (n+1) system in the unknowns (l_1..l_n, t).
template <std::size_t n>
Stab judge_simplex(const Point<n>& p, const Point<n>& q, const std::vector<Point<n>>& v) {
  constexpr std::size_t m = n + 1;
  std::vector<std::vector<mpq_class>> a(m, std::vector<mpq_class>(m + 1));
  for (std::size_t r = 0; r < n; ++r) {
    for (std::size_t i = 0; i < n; ++i) a[r][i] = v[i][r];
    a[r][n] = mpq_class(p[r]) - mpq_class(q[r]);  // -(Q - P) t
    a[r][m] = p[r];
  }
  for (std::size_t i = 0; i < n; ++i) a[n][i] = 1;
  a[n][m] = 1;
  std::size_t rank = 0;
  std::vector<std::size_t> pivot_col;
  for (std::size_t c = 0; c < m && rank < m; ++c) {
    std::size_t r = rank;
    while (r < m && a[r][c] == 0) ++r;
    if (r == m) continue;
    std::swap(a[r], a[rank]);
    for (std::size_t k = 0; k < m; ++k)
      if (k != rank && a[k][c] != 0) {
        const mpq_class f = a[k][c] / a[rank][c];
        for (std::size_t j = c; j <= m; ++j) a[k][j] -= f * a[rank][j];
      }
    pivot_col.push_back(c);
    ++rank;
  }
  if (rank < m) {
    // Either the line lies in the face's plane or is parallel to it.
    for (std::size_t r = rank; r < m; ++r)
      if (a[r][m] != 0) return Stab::Miss;  // parallel: no intersection
    return Stab::InPlane;
  }
  bool zero = false;
  for (std::size_t r = 0; r < m; ++r) {
    if (pivot_col[r] == n) continue;  // t
    const mpq_class l = a[r][m] / a[r][pivot_col[r]];
    if (l < 0) return Stab::Miss;
    zero = zero || l == 0;
  }
  return zero ? Stab::Boundary : Stab::Interior;
}

template <std::size_t n>
Point<n> grid_point(std::mt19937& rng, int range) {
  std::uniform_int_distribution<int> d(-range, range);
  Point<n> p;
  for (auto& x : p) x = d(rng);
  return p;
}

template <std::size_t n>
void check_theorem3(std::mt19937& rng, int cases) {
  int checked = 0;
  for (int t = 0; t < cases; ++t) {
    std::vector<Point<n>> v;
    for (std::size_t i = 0; i < n; ++i) v.push_back(grid_point<n>(rng, 2));
    Face<n> f;
    try {
      f = make_face<Exact, n>(v);
    } catch (const Error&) {
      continue;  // degenerate simplex
    }
    const Point<n> p = grid_point<n>(rng, 3), q = grid_point<n>(rng, 3);
    if (p == q) continue;
    const Stab expect = judge_simplex<n>(p, q, v);
    REQUIRE(stabs<Exact, n>(p, q, f) == expect);
    REQUIRE(stabs<Filtered, n>(p, q, f) == expect);
    // Reversing the line flips every sign but not the verdict (Exercise 4).
    REQUIRE(stabs<Filtered, n>(q, p, f) == expect);
    ++checked;
  }
  REQUIRE(checked > cases / 4);
}

}  // namespace

TEST_CASE("Exercise 4: triangle ABC and the lines PQ, RP, PR, QP") {
  const auto f = make_face<Filtered, 3>({{1, 0, 0}, {2, 1, 1}, {1, 0, 2}});
  REQUIRE(f.boundary.size() == 3);
  const Point<3> P{0, 1, 1}, Q{2, 0, 2}, R{4, 0, 4};
  // PQ meets the plane x - y = 1 at (4/3, 1/3, 5/3), on the edge BC.
  CHECK(stabs<Exact, 3>(P, Q, f) == Stab::Boundary);
  CHECK(stabs<Exact, 3>(R, P, f) == Stab::Miss);
  // PR and QP are RP and PQ reversed: all signs flip, the verdicts stay.
  CHECK(stabs<Exact, 3>(P, R, f) == Stab::Miss);
  CHECK(stabs<Exact, 3>(Q, P, f) == Stab::Boundary);
}

TEST_CASE("Theorem 3 agrees with an exact segment-simplex intersection, n = 2..5") {
  std::mt19937 rng(11);
  check_theorem3<2>(rng, 400);
  check_theorem3<3>(rng, 400);
  check_theorem3<4>(rng, 300);
  check_theorem3<5>(rng, 200);
}

TEST_CASE("faces drop points that are not extreme") {
  const auto f =
      make_face<Filtered, 3>({{0, 0, 1}, {2, 0, 1}, {1, 0, 1}, {2, 2, 1}, {0, 2, 1}, {1, 1, 1}, {0, 0, 1}});
  CHECK(f.vertices.size() == 4);
  CHECK(f.boundary.size() == 4);
  const auto s = make_face<Exact, 2>({{0, 0}, {1, 1}, {3, 3}, {2, 2}});
  CHECK(s.vertices == std::vector<Point<2>>{{0, 0}, {3, 3}});
}

TEST_CASE("bad faces and lines get an error that names the rule") {
  auto rule_of = [](auto&& f) -> std::string {
    try {
      f();
    } catch (const Error& e) {
      return e.rule();
    }
    return "none";
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  CHECK(rule_of([&] { make_face<Filtered, 3>({{0, 0, 0}, {1, 0, nan}, {0, 1, 0}}); }) == "point.finite");
  CHECK(rule_of([&] { make_face<Filtered, 3>({{0, 0, 0}, {1, 0, inf}, {0, 1, 0}}); }) == "point.finite");
  CHECK(rule_of([] { make_face<Filtered, 3>({{0, 0, 0}, {1, 0, 0}}); }) == "face.too_few_points");
  CHECK(rule_of([] { make_face<Filtered, 3>({{0, 0, 0}, {1, 0, 0}, {0, 0, 0}}); }) == "face.too_few_points");
  CHECK(rule_of([] { make_face<Filtered, 3>({{0, 0, 0}, {1, 1, 1}, {2, 2, 2}}); }) == "face.degenerate");
  CHECK(rule_of([] {
          make_face<Filtered, 3>({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}});
        }) == "face.not_planar");
  CHECK(rule_of([] { make_face<Filtered, 2>({{0, 0}, {0, 0}}); }) == "face.too_few_points");
  const auto f = make_face<Filtered, 3>({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
  CHECK(rule_of([&] { stabs<Filtered, 3>({1, 1, 1}, {1, 1, 1}, f); }) == "line.distinct_points");
  CHECK(rule_of([&] { stabs<Filtered, 3>({1, 1, nan}, {1, 2, 1}, f); }) == "point.finite");
  // A near-planar face (off by one unit in the last place) is not planar.
  CHECK(rule_of([] {
          make_face<Filtered, 3>({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0x1p-1074}});
        }) == "face.not_planar");
}

TEST_CASE("faces built at extreme magnitudes agree between Filtered and Exact") {
  for (double s : {1e-300, 1e-200, 1e200, 1e300}) {
    const std::vector<Point<3>> v{{0, 0, s}, {s, 0, s}, {0, s, s}};
    const auto fe = make_face<Exact, 3>(v);
    const auto ff = make_face<Filtered, 3>(v);
    REQUIRE(fe.vertices == ff.vertices);
    const Point<3> p{s / 4, s / 4, 0}, q{s / 4, s / 4, 2 * s};
    REQUIRE(stabs<Exact, 3>(p, q, fe) == Stab::Interior);
    REQUIRE(stabs<Filtered, 3>(p, q, ff) == Stab::Interior);
    const Point<3> r{s, s, 0}, t{0, 0, 2 * s};  // through the middle of edge (s,0)-(0,s)
    REQUIRE(stabs<Exact, 3>(r, t, fe) == Stab::Boundary);
    REQUIRE(stabs<Filtered, 3>(r, t, ff) == Stab::Boundary);
  }
}

TEST_CASE("a face with more points than the facet search can afford is refused, not left to hang") {
  std::vector<Point<5>> pts;
  for (int i = 0; i < 200; ++i)
    pts.push_back({double(i), double(i * i % 7), double(i % 3), double(i % 5), 0});
  try {
    make_face<Filtered, 5>(pts);
    FAIL("no error");
  } catch (const Error& e) {
    CHECK(e.rule() == "face.too_many_points");
    CHECK(std::string(e.what()).find("at most") != std::string::npos);
  }
  // A 64-gon in the 3-space is fine.
  std::vector<Point<3>> ring;
  for (int i = 0; i < 64; ++i)
    ring.push_back({std::cos(i * 0.09817477042468103), std::sin(i * 0.09817477042468103), 1});
  CHECK(make_face<Filtered, 3>(ring).vertices.size() >= 3);
}

TEST_CASE("a face of 200,000 points of the 5-space is refused, the facet search's cost not overflowing") {
  // Regression: binomial(k, 4) k in std::size_t wrapped from about 100,000
  // points on, and the cap let the face through to a search of 10^25 steps.
  std::vector<Point<5>> pts;
  for (int i = 0; i < 200000; ++i) pts.push_back({double(i), double(i % 7), double(i % 3), double(i % 5), 0});
  try {
    make_face<Filtered, 5>(pts);
    FAIL("no error");
  } catch (const Error& e) {
    CHECK(e.rule() == "face.too_many_points");
    CHECK(std::string(e.what()).find("got 200000") != std::string::npos);
  }
  CHECK(detail::max_face_points(2) == 4472);
  CHECK(detail::max_face_points(3) == 342);
  CHECK(detail::max_face_points(4) == 105);
  CHECK(detail::max_face_points(5) == 55);
}

TEST_CASE("repeated points are dropped in one sort, keeping first occurrences in input order") {
  // 0.0 and -0.0 are one point, kept as first written.
  const std::vector<Point<3>> pts{{1, 0, 0}, {0, -0.0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 0}, {0, 1, 0}};
  const auto d = detail::distinct_points<3>(pts);
  REQUIRE(d == std::vector<Point<3>>{{1, 0, 0}, {0, 0, 0}, {0, 1, 0}});
  CHECK(std::signbit(d[1][1]));
  // A face of 100,000 points (40 distinct) is built: the duplicates cost a
  // sort, not a quadratic scan, before the cap counts the distinct ones.
  std::vector<Point<3>> many;
  for (int i = 0; i < 100000; ++i) {
    const double a = (i % 40) * 0.15707963267948966;
    many.push_back({std::cos(a), std::sin(a), 1});
  }
  CHECK(make_face<Filtered, 3>(many).vertices.size() >= 3);
}

namespace {

// The rule a predicate's Error names, or "" when it answered.
template <class F>
std::string rule_of(F f) {
  try {
    f();
  } catch (const Error& e) {
    return e.rule();
  }
  return "";
}

template <class K>
void check_non_finite_refused() {
  const double bad[] = {std::nan(""), HUGE_VAL, -HUGE_VAL};
  for (const double x : bad) {
    for (std::size_t slot = 0; slot < 4; ++slot) {
      HPoint<3> p{0, 0, 0, 1}, q{1, 0, 0, 1};
      Flat<3> f{{HPoint<3>{0, 1, 0, 1}, HPoint<3>{0, 0, 1, 1}}, 1};
      (slot == 0 ? p[0] : slot == 1 ? q[1] : slot == 2 ? f.points[0][2] : f.points[1][0]) = x;
      INFO(K::name << " slot " << slot << " value " << x);
      CHECK(rule_of([&] { side<K, 3>(p, q, f); }) == "point.finite");
      CHECK(rule_of([&] {
              orientation<K, 4>(std::array<HPoint<3>, 4>{p, q, f.points[0], f.points[1]});
            }) == "point.finite");
    }
  }
}

}  // namespace

TEST_CASE("side and orientation refuse NaN and infinite coordinates with an Error in every kernel") {
  check_non_finite_refused<Double>();
  check_non_finite_refused<Filtered>();
  check_non_finite_refused<Exact>();
  // The same points, finite, are answered (the line meets the flat's line
  // off the segment: a definite sign).
  const Flat<3> f{{HPoint<3>{0, 1, 0, 1}, HPoint<3>{0, 0, 1, 1}}, 1};
  CHECK(side<Filtered, 3>({0, 0, 0, 1}, {1, 0, 0, 1}, f) == side<Exact, 3>({0, 0, 0, 1}, {1, 0, 0, 1}, f));
}
