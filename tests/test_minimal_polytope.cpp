// The minimal polytope (Definition 3, Theorem 4, Sect. 4.3.5) in n = 2..5
// and every configuration, with the Exact kernel as the judge and Filtered
// required to give identical cones.
#include <catch2/catch.hpp>
#include <random>

#include "cases_ran.hpp"
#include "nvis/geometry/stabs.hpp"
#include "nvis/instances.hpp"
#include "nvis/kernels/kernels.hpp"
#include "nvis/polytope/lattice.hpp"
#include "nvis/polytope/minimal_polytope.hpp"
#include "nvis/testing/face_pair_cases.hpp"
#include "nvis/testing/nonminimal_polytope.hpp"
#include "nvis/testing/validate.hpp"

using namespace nvis;
using namespace nvis::testing;

namespace {

Configuration expected(Kind k) {
  switch (k) {
    case Kind::Regular:
      return Configuration::Regular;
    case Kind::BoundaryB:
    case Kind::BoundaryBoth:
      return Configuration::Boundary;
    default:
      return Configuration::Interior;
  }
}

template <std::size_t n>
bool in_some(const std::vector<LineCone<Exact, n>>& cones, const LineVec<Exact, n>& l) {
  for (const auto& c : cones)
    if (c.contains(l)) return true;
  return false;
}

// Property 1: every line a ^ b, a in A, b in B, is in the polytope(s).
template <std::size_t n>
void check_property1(std::mt19937_64& rng, const Face<n>& A, const Face<n>& B,
                     const std::vector<LineCone<Exact, n>>& cones) {
  for (int k = 0; k < 30; ++k) {
    const Point<n> a = face_point<n>(rng, A), b = face_point<n>(rng, B);
    if (a == b) continue;
    INFO("a = " << a[0] << "," << a[1] << " b = " << b[0] << "," << b[1]);
    REQUIRE(in_some<n>(cones, line_vec<Exact, n>(homogeneous<n>(a), homogeneous<n>(b))));
  }
}

// Property 2: a line through points near the faces that lies in a polytope
// stabs both faces (lines in a face's hyperplane are excluded by Theorem 3).
template <std::size_t n>
void check_property2(std::mt19937_64& rng, const Face<n>& A, const Face<n>& B,
                     const std::vector<LineCone<Exact, n>>& cones) {
  for (int k = 0; k < 60; ++k) {
    Point<n> p = face_point<n>(rng, A), q = face_point<n>(rng, B);
    for (std::size_t i = 0; i < n; ++i)
      p[i] += rand_int(rng, -2, 2) / 8.0, q[i] += rand_int(rng, -2, 2) / 8.0;
    if (p == q || !in_some<n>(cones, line_vec<Exact, n>(homogeneous<n>(p), homogeneous<n>(q)))) continue;
    CHECK(stabs<Exact, n>(p, q, A) != Stab::Miss);
    CHECK(stabs<Exact, n>(p, q, B) != Stab::Miss);
  }
}

// The distinct generators that no cone of the others contains.
template <std::size_t n>
std::size_t extreme_generators(const std::vector<LineVec<Exact, n>>& gens) {
  std::vector<LineVec<Exact, n>> u;
  for (const auto& g : gens)
    if (std::find(u.begin(), u.end(), g) == u.end()) u.push_back(g);
  std::size_t count = 0;
  for (std::size_t i = 0; i < u.size(); ++i) {
    auto others = u;
    others.erase(others.begin() + static_cast<std::ptrdiff_t>(i));
    bool inside = false;
    try {
      inside = LineCone<Exact, n>::hull(others).contains(u[i]);
    } catch (const Error&) {  // the others span less: u[i] is needed
    }
    count += inside ? 0 : 1;
  }
  return count;
}

// Sect. 4.3.3: the generators of a regular or boundary pair are weakly on one
// side of every boundary flat's hyperplane, of A and of B.
template <std::size_t n>
void check_one_sided(const Face<n>& A, const Face<n>& B, const std::vector<LineVec<Exact, n>>& gens) {
  for (const Face<n>* f : {&A, &B})
    for (const auto& flat : f->boundary) {
      const auto h = flat_vec<Exact, n>(flat.points, flat.orientation);
      Sides s = sides_of<Exact, line_space_dim<n>>(h, gens);
      CHECK(!s.cuts());
    }
}

template <std::size_t n>
void check_same(const MinimalPolytope<Exact, n>& e, const MinimalPolytope<Filtered, n>& f) {
  REQUIRE(e.configuration == f.configuration);
  const auto ce = e.polytopes();
  const auto cf = f.polytopes();
  REQUIRE(ce.size() == cf.size());
  for (std::size_t i = 0; i < ce.size(); ++i) {
    REQUIRE(ce[i].num_vertices() == cf[i].num_vertices());
    REQUIRE(ce[i].num_facets() == cf[i].num_facets());
    CHECK(ce[i].edges() == cf[i].edges());
    for (std::size_t v = 0; v < ce[i].num_vertices(); ++v) {
      CHECK(Filtered::exact(cf[i].vertex(v)) == ce[i].vertex(v));
      CHECK(ce[i].facets_of(v) == cf[i].facets_of(v));
    }
  }
}

template <std::size_t n>
void check_definition3(Kind kind, std::uint64_t count) {
  nvis_test::require_ran(count, "Definition 3");
  std::mt19937_64 rng(101 * n + static_cast<unsigned>(kind));
  for (std::uint64_t t = 0; t < count; ++t) {
    const auto [A, B] = make_faces<Exact, n>(rng, kind, n <= 3 ? t % 3 : n == 4 ? t % 2 : 0);
    const auto mp = minimal_polytope<Exact, n>(A, B);
    REQUIRE(mp.configuration == expected(kind));
    REQUIRE(mp.pairs.size() == (kind == Kind::InteriorA ? 2u : kind == Kind::InteriorBoth ? 4u : 1u));
    const auto cones = mp.polytopes();
    for (const auto& c : cones) {
      const auto r = validate(c, n <= 3);
      INFO((r.ok() ? "" : r.problems.front()));
      REQUIRE(r.ok());
    }
    check_property1<n>(rng, A, B, cones);
    check_property2<n>(rng, A, B, cones);
    const auto pairs = regular_pairs<Exact, n>(A, B, classify<Exact, n>(A, B));
    for (std::size_t i = 0; i < pairs.size(); ++i) {
      const auto gens = line_generators<Exact, n>(pairs[i].first, pairs[i].second);
      check_one_sided<n>(A, B, gens);
      if (mp.pairs[i].size() == 1) CHECK(mp.pairs[i][0].num_vertices() == extreme_generators<n>(gens));
    }
    check_same<n>(mp, minimal_polytope<Filtered, n>(A, B));
    // The polytope of (B, A) holds the same lines, oriented from B to A.
    const auto back = minimal_polytope<Exact, n>(B, A).polytopes();
    for (const auto& c : back)
      for (const auto& v : c.vertices()) CHECK(in_some<n>(cones, Exact::negate(v)));
  }
}

// In n = 5 a pair of cut 4-simplices spans cones with thousands of facets
// (about 16,000 were measured for two random 4-simplices), so the
// [slow] n = 5 run leaves out the kind with both faces cut.
template <std::size_t n>
void check_all_kinds(std::uint64_t count) {
  for (Kind kind : all_kinds) {
    if (n == 5 && kind == Kind::InteriorBoth) continue;
    INFO("kind " << static_cast<int>(kind));
    check_definition3<n>(kind, count);
  }
}

template <std::size_t n>
std::vector<Point<n>> standard_simplex(double h) {
  std::vector<Point<n>> pts;
  for (std::size_t i = 0; i < n; ++i) {
    Point<n> p{};
    if (i > 0) p[i - 1] = 1;
    p[n - 1] = h;
    pts.push_back(p);
  }
  return pts;
}

template <class K, std::size_t n>
std::vector<std::size_t> simplex_f_vector() {
  const auto A = make_face<K, n>(standard_simplex<n>(0)), B = make_face<K, n>(standard_simplex<n>(1));
  const auto mp = minimal_polytope<K, n>(A, B);
  REQUIRE(mp.configuration == Configuration::Regular);
  REQUIRE(mp.polytopes().size() == 1);
  return f_vector(mp.polytopes()[0]);
}

}  // namespace

TEST_CASE("Definition 3 in n = 2", "[minimal]") {
  check_all_kinds<2>(iterations(10));
}
TEST_CASE("Definition 3 in n = 3", "[minimal]") {
  check_all_kinds<3>(iterations(6));
}
TEST_CASE("Definition 3 in n = 4", "[minimal]") {
  check_all_kinds<4>(iterations(2));
}
TEST_CASE("Definition 3 in n = 5", "[minimal][slow]") {
  check_all_kinds<5>(iterations(1));
}

TEST_CASE("f-vectors of two standard simplices, n = 3 and 4") {
  CHECK(simplex_f_vector<Filtered, 3>() == std::vector<std::size_t>{9, 30, 47, 36, 12});
  CHECK(simplex_f_vector<Exact, 3>() == std::vector<std::size_t>{9, 30, 47, 36, 12});
  CHECK(simplex_f_vector<Filtered, 4>() ==
        std::vector<std::size_t>{16, 108, 406, 940, 1392, 1316, 760, 240, 32});
}

TEST_CASE("f-vector of two standard 4-simplices", "[slow]") {
  CHECK(simplex_f_vector<Filtered, 5>() == std::vector<std::size_t>{25, 280, 1870, 8340, 26304, 60490, 102860,
                                                                    129480, 119280, 78309, 34920, 9720, 1440,
                                                                    80});
}

namespace {

// Faces overlapping on H_A ^ H_B: the cone of the a_i ^ b_j contains lines of
// that flat with both orientations; the polytope is returned as k + 1 pointed
// parts, k the dimension of the cone's lineality space.
template <std::size_t n>
void check_overlap(const std::vector<Point<n>>& a, const std::vector<Point<n>>& b, Configuration config,
                   std::size_t pairs, std::size_t parts_per_pair) {
  const auto A = make_face<Exact, n>(a), B = make_face<Exact, n>(b);
  const auto mp = minimal_polytope<Exact, n>(A, B);
  REQUIRE(mp.configuration == config);
  REQUIRE(mp.pairs.size() == pairs);
  for (const auto& p : mp.pairs) CHECK(p.size() == parts_per_pair);
  const auto cones = mp.polytopes();
  for (const auto& c : cones) CHECK(validate(c, n <= 3).ok());
  std::mt19937_64 rng(7);
  for (int k = 0; k < 10; ++k) {
    check_property1<n>(rng, A, B, cones);
    check_property2<n>(rng, A, B, cones);
  }
  check_same<n>(mp, minimal_polytope<Filtered, n>(A, B));
}

}  // namespace

TEST_CASE("two triangles sharing an edge: two pointed parts") {
  check_overlap<3>({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 0, 0}, {1, 0, 0}, {0, 0, 1}},
                   Configuration::Boundary, 1, 2);
  // Lines from near one end of the edge on A to near the other on B, both ways.
  const auto A = make_face<Exact, 3>({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
  const auto B = make_face<Exact, 3>({{0, 0, 0}, {1, 0, 0}, {0, 0, 1}});
  const auto cones = minimal_polytope<Exact, 3>(A, B).polytopes();
  const HPoint<3> a0{0.125, 0.125, 0, 1}, a1{0.875, 0.0625, 0, 1}, b0{0.125, 0, 0.125, 1},
      b1{0.875, 0, 0.0625, 1};
  CHECK(in_some<3>(cones, line_vec<Exact, 3>(a0, b1)));
  CHECK(in_some<3>(cones, line_vec<Exact, 3>(a1, b0)));
}

TEST_CASE("a triangle touching the inside of an edge with a vertex: two pointed parts") {
  check_overlap<3>({{0, 0, 0}, {2, 0, 0}, {0, 1, 0}}, {{1, 0, 0}, {1, -1, 1}, {0, -1, 1}},
                   Configuration::Boundary, 1, 2);
}

TEST_CASE("segments sharing an end point (n = 2) and triangles sharing a vertex are pointed") {
  check_overlap<2>({{0, 0}, {1, 0}}, {{0, 0}, {0, 1}}, Configuration::Boundary, 1, 1);
  check_overlap<3>({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 0, 0}, {-1, 0, 1}, {0, -1, 1}},
                   Configuration::Boundary, 1, 1);
}

TEST_CASE("a wall standing on a floor: two cut pairs of two parts each") {
  check_overlap<3>({{-2, -2, 0}, {2, -2, 0}, {2, 2, 0}, {-2, 2, 0}},
                   {{0, -1, 0}, {0, 1, 0}, {0, 1, 1}, {0, -1, 1}}, Configuration::Interior, 2, 2);
}

TEST_CASE("tetrahedra sharing a triangle (n = 4): four pointed parts") {
  check_overlap<4>({{0, 0, 0, 0}, {1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}},
                   {{0, 0, 0, 0}, {1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 0, 1}}, Configuration::Boundary, 1, 4);
}

namespace {

template <std::size_t n>
void check_nonminimal(std::uint64_t count) {
  nvis_test::require_ran(count, "non-minimal polytope");
  std::mt19937_64 rng(31 + n);
  for (std::uint64_t t = 0; t < count; ++t) {
    const auto [A, B] = make_faces<Exact, n>(rng, t % 2 ? Kind::Regular : Kind::BoundaryB, t % 2);
    const auto mp = minimal_polytope<Exact, n>(A, B).polytopes();
    const auto nm = nonminimal_polytope<Exact, n>(A, B);
    REQUIRE(nm.size() == mp.size());
    const auto r = validate(nm[0]);
    INFO((r.ok() ? "" : r.problems.front()));
    REQUIRE(r.ok());
    // It holds the minimal polytope, with at least as many vertices.
    for (const auto& v : mp[0].vertices()) CHECK(nm[0].contains(v));
    CHECK(nm[0].num_vertices() >= mp[0].num_vertices());
    const auto nf = nonminimal_polytope<Filtered, n>(A, B);
    REQUIRE(nf[0].num_vertices() == nm[0].num_vertices());
    for (std::size_t v = 0; v < nm[0].num_vertices(); ++v)
      CHECK(Filtered::exact(nf[0].vertex(v)) == nm[0].vertex(v));
  }
}

}  // namespace

TEST_CASE("the non-minimal polytope of earlier work contains the minimal one, n = 2..4") {
  check_nonminimal<2>(iterations(6));
  check_nonminimal<3>(iterations(6));
  check_nonminimal<4>(iterations(2));
}
