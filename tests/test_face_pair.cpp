// Classification of two faces (regular / boundary / interior, Sect. 4.3.5)
// and the cut of a face along the other's hyperplane, Exact as the judge and
// Filtered required to agree.
#include <catch2/catch.hpp>
#include <random>

#include "cases_ran.hpp"
#include "nvis/instances.hpp"
#include "nvis/kernels/kernels.hpp"
#include "nvis/polytope/cone.hpp"
#include "nvis/polytope/face_cut.hpp"
#include "nvis/polytope/face_pair.hpp"
#include "nvis/testing/face_pair_cases.hpp"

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
void check_classification() {
  std::mt19937_64 rng(11 + n);
  nvis_test::require_ran(iterations(20), "classification");
  for (Kind kind : all_kinds)
    for (std::uint64_t t = 0; t < iterations(20); ++t) {
      const auto [A, B] = make_faces<Exact, n>(rng, kind, t % 3);
      const auto p = classify<Exact, n>(A, B);
      REQUIRE(p.configuration == expected(kind));
      if (kind == Kind::Regular) CHECK((!p.b_against_ha.touches() && !p.a_against_hb.touches()));
      if (kind == Kind::BoundaryB || kind == Kind::BoundaryBoth) CHECK(p.b_against_ha.touches());
      if (kind == Kind::BoundaryBoth) CHECK(p.a_against_hb.touches());
      CHECK(classify<Filtered, n>(A, B).configuration == p.configuration);
      CHECK(classify<Exact, n>(B, A).configuration == p.configuration);
    }
}

// The cone over the points and the face's off-plane basis point: a point x of
// H_F lies in it iff x is in the convex hull of the points.
template <std::size_t n>
Cone<n + 1, Exact> hull_with_apex(std::vector<Exact::Vec<n + 1>> pts, const Face<n>& f) {
  const HPoint<n> g = f.off_plane;
  pts.push_back(Exact::make_vec<n + 1>([g](auto tag) {
    using T = typename decltype(tag)::type;
    std::array<T, n + 1> v;
    for (std::size_t i = 0; i <= n; ++i) v[i] = T(g[i]);
    return v;
  }));
  return Cone<n + 1, Exact>::hull(pts);
}

template <std::size_t n>
Exact::Vec<n + 1> hvec(const Point<n>& p) {
  return vertex_vecs<Exact, n>(Face<n>{{p}, {}, {}, {}}).front();
}

template <std::size_t n>
void check_cut() {
  std::mt19937_64 rng(23 + n);
  nvis_test::require_ran(iterations(20), "face cut");
  for (std::uint64_t t = 0; t < iterations(20); ++t) {
    const auto [A, B] = make_faces<Exact, n>(rng, Kind::InteriorBoth, t % 3);
    const auto h = hyperplane_covector<Exact, n>(B);
    const auto cut = cut_face<Exact, n>(A, h);
    REQUIRE(cut.positive);
    REQUIRE(cut.negative);
    const auto whole = hull_with_apex<n>(vertex_vecs<Exact, n>(A), A);
    const std::array<const std::vector<Exact::Vec<n + 1>>*, 2> parts{&*cut.positive, &*cut.negative};
    for (int side = 0; side < 2; ++side) {
      const Sign want = side == 0 ? Sign::Positive : Sign::Negative;
      for (const auto& v : *parts[side]) {
        CHECK(Exact::sign_dot(h, v) != -want);
        CHECK(whole.contains(v));  // in A (v lies on H_A by construction)
      }
      // Every listed point is a vertex of the part: none is redundant.
      const auto c = hull_with_apex<n>(*parts[side], A);
      CHECK(c.num_vertices() == parts[side]->size() + 1);
      for (int k = 0; k < 20; ++k) {
        const auto x = hvec<n>(face_point<n>(rng, A));
        if (Exact::sign_dot(h, x) != -want) CHECK(c.contains(x));
      }
    }
    const auto f = cut_face<Filtered, n>(A, hyperplane_covector<Filtered, n>(B));
    REQUIRE(f.positive->size() == cut.positive->size());
    for (std::size_t i = 0; i < f.positive->size(); ++i)
      CHECK(Filtered::exact((*f.positive)[i]) == (*cut.positive)[i]);
  }
}

}  // namespace

TEST_CASE("face pairs are classified exactly, n = 2..5") {
  check_classification<2>();
  check_classification<3>();
  check_classification<4>();
  check_classification<5>();
}

TEST_CASE("coplanar faces are an error") {
  const auto A = make_face<Exact, 3>({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
  const auto B = make_face<Exact, 3>({{5, 5, 0}, {6, 5, 0}, {5, 7, 0}});
  try {
    classify<Exact, 3>(A, B);
    FAIL("no error");
  } catch (const Error& e) {
    CHECK(e.rule() == "faces.coplanar");
  }
}

TEST_CASE("a face cut along a hyperplane gives the two closed parts, n = 2..5") {
  check_cut<2>();
  check_cut<3>();
  check_cut<4>();
  check_cut<5>();
}

TEST_CASE("the edges of a square are its four sides") {
  const auto f = make_face<Exact, 3>({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0.5, 0, 0}});
  const auto e = face_edges<Exact, 3>(f);
  CHECK(e.size() == 4);
}
