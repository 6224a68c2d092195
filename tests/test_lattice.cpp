// The face lattice and the f-vector (lattice.hpp, face_count.hpp): the count
// against closed forms (simplices, cubes, cross-polytopes, products of
// simplices, pyramids) of cones built by the hull, up to the dimension of the
// n = 5 line space and past every word width of the count; and the count and
// the lattice against the quadratic derivation the library used before
// 2026-12-22, kept here as the reference, on random polytopes and minimal
// polytopes, with Euler's relation.
#include <algorithm>
#include <array>
#include <catch2/catch.hpp>
#include <cstddef>
#include <random>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "nvis/kernels/kernels.hpp"
#include "nvis/polytope/lattice.hpp"
#include "nvis/polytope/minimal_polytope.hpp"
#include "nvis/testing/face_pair_cases.hpp"
#include "nvis/testing/validate.hpp"

using namespace nvis;

namespace {

using FVector = std::vector<std::size_t>;

// The reference: each face G's candidates G & V(f) over all facets, made
// distinct in a hash set, and their maximal ones by pairwise inclusion
// (detail::maximal_subsets, which the lattice under test does not use).
template <std::size_t D, class K>
std::vector<std::vector<IndexSet>> reference_levels(const Cone<D, K>& c) {
  const auto facets = facet_vertex_sets(c);
  std::vector<std::vector<IndexSet>> levels{facets};
  while (levels.size() < D - 1) {
    std::unordered_set<IndexSet, IndexSetHash> next;
    for (const auto& g : levels.back()) {
      std::unordered_set<IndexSet, IndexSetHash> cand;
      for (const auto& f : facets) {
        IndexSet s = g & f;
        if (s.count() > 0 && !(s == g)) cand.insert(std::move(s));
      }
      for (auto& s : nvis::detail::maximal_subsets(std::vector<IndexSet>(cand.begin(), cand.end())))
        next.insert(std::move(s));
    }
    levels.emplace_back(next.begin(), next.end());
  }
  return levels;
}

FVector f_vector_of(const std::vector<std::vector<IndexSet>>& levels) {
  FVector f;
  for (auto it = levels.rbegin(); it != levels.rend(); ++it) f.push_back(it->size());
  return f;
}

// Faces of one level as sorted lists of vertices, to compare two lattices.
std::vector<std::vector<std::size_t>> sorted_faces(const std::vector<IndexSet>& level) {
  std::vector<std::vector<std::size_t>> out;
  for (const auto& s : level) {
    out.emplace_back();
    s.for_each([&](std::size_t v) { out.back().push_back(v); });
  }
  std::sort(out.begin(), out.end());
  return out;
}

// Sum of (-1)^k f_k over the proper faces: 1 - (-1)^d for a d-polytope.
long euler_sum(const FVector& f) {
  long s = 0;
  for (std::size_t k = 0; k < f.size(); ++k) s += (k % 2 ? -1 : 1) * static_cast<long>(f[k]);
  return s;
}

long euler_expected(std::size_t d) {
  return d % 2 ? 2 : 0;
}

std::size_t choose(std::size_t n, std::size_t k) {
  if (k > n) return 0;
  std::size_t r = 1;
  for (std::size_t i = 1; i <= k; ++i) r = r * (n - k + i) / i;
  return r;
}

// The cone over points p of R^(D-1): generators (p, 1).
template <std::size_t D, class K>
Cone<D, K> cone_of(const std::vector<std::array<int, D - 1>>& pts) {
  std::vector<typename K::template Vec<D>> g;
  for (const auto& p : pts)
    g.push_back(K::template make_vec<D>([&p](auto tag) {
      using T = typename decltype(tag)::type;
      std::array<T, D> r;
      for (std::size_t i = 0; i + 1 < D; ++i) r[i] = T(p[i]);
      r[D - 1] = T(1);
      return r;
    }));
  return Cone<D, K>::hull(g);
}

template <std::size_t d>
using Points = std::vector<std::array<int, d>>;

template <std::size_t d>
Points<d> simplex_points() {
  Points<d> v(d + 1, std::array<int, d>{});
  for (std::size_t i = 0; i < d; ++i) v[i + 1][i] = 1;
  return v;
}

template <std::size_t d>
Points<d> cube_points() {
  Points<d> v;
  for (std::size_t m = 0; m < (std::size_t{1} << d); ++m) {
    std::array<int, d> p{};
    for (std::size_t i = 0; i < d; ++i) p[i] = static_cast<int>((m >> i) & 1);
    v.push_back(p);
  }
  return v;
}

template <std::size_t d>
Points<d> cross_points() {
  Points<d> v;
  for (std::size_t i = 0; i < d; ++i)
    for (int s : {-1, 1}) {
      std::array<int, d> p{};
      p[i] = s;
      v.push_back(p);
    }
  return v;
}

// Delta_a x Delta_b in R^(a+b).
template <std::size_t a, std::size_t b>
Points<a + b> product_points() {
  Points<a + b> v;
  for (const auto& x : simplex_points<a>())
    for (const auto& y : simplex_points<b>()) {
      std::array<int, a + b> p{};
      std::copy(x.begin(), x.end(), p.begin());
      std::copy(y.begin(), y.end(), p.begin() + a);
      v.push_back(p);
    }
  return v;
}

// The pyramid over P (in R^d) with apex e_(d+1).
template <std::size_t d>
Points<d + 1> pyramid_points(const Points<d>& base) {
  Points<d + 1> v;
  for (const auto& x : base) {
    std::array<int, d + 1> p{};
    std::copy(x.begin(), x.end(), p.begin());
    v.push_back(p);
  }
  v.push_back({});
  v.back()[d] = 1;
  return v;
}

FVector simplex_f(std::size_t d) {
  FVector f;
  for (std::size_t k = 0; k < d; ++k) f.push_back(choose(d + 1, k + 1));
  return f;
}

FVector cube_f(std::size_t d) {
  FVector f;
  for (std::size_t k = 0; k < d; ++k) f.push_back((std::size_t{1} << (d - k)) * choose(d, k));
  return f;
}

FVector cross_f(std::size_t d) {
  FVector f;
  for (std::size_t k = 0; k < d; ++k) f.push_back((std::size_t{2} << k) * choose(d, k + 1));
  return f;
}

// Faces of a product are products of nonempty faces (the factors included).
FVector product_f(const FVector& p, const FVector& q) {
  FVector pp = p, qq = q;
  pp.push_back(1);
  qq.push_back(1);
  FVector f(pp.size() + qq.size() - 2, 0);
  for (std::size_t i = 0; i < pp.size(); ++i)
    for (std::size_t j = 0; j < qq.size(); ++j)
      if (i + j < f.size()) f[i + j] += pp[i] * qq[j];
  return f;
}

// f_k(pyr P) = f_k(P) + f_(k-1)(P), with f_(-1) = f_d = 1.
FVector pyramid_f(const FVector& p) {
  FVector f(p.size() + 1, 0);
  for (std::size_t k = 0; k < f.size(); ++k) f[k] = (k < p.size() ? p[k] : 1) + (k == 0 ? 1 : p[k - 1]);
  return f;
}

template <std::size_t D, class K = Exact>
void check_closed_form(const Points<D - 1>& pts, const FVector& expect, bool with_lattice = true) {
  const auto c = cone_of<D, K>(pts);
  CHECK(f_vector(c) == expect);
  if (with_lattice) CHECK(face_lattice(c).f_vector() == expect);
  CHECK(euler_sum(expect) == euler_expected(D - 1));
}

template <std::size_t... d>
void check_simplices(std::index_sequence<d...>) {
  (check_closed_form<d + 2>(simplex_points<d + 1>(), simplex_f(d + 1)), ...);
}

template <std::size_t... d>
void check_cross_polytopes(std::index_sequence<d...>) {
  (check_closed_form<d + 3>(cross_points<d + 2>(), cross_f(d + 2), d + 2 <= 8), ...);
}

template <std::size_t... d>
void check_cubes(std::index_sequence<d...>) {
  (check_closed_form<d + 3>(cube_points<d + 2>(), cube_f(d + 2), d + 2 <= 7), ...);
}

// Random integer points of R^(D-1) until their hull is full-dimensional.
template <std::size_t D>
Cone<D, Exact> random_cone(std::mt19937_64& rng, std::size_t points, int range) {
  std::uniform_int_distribution<int> coord(-range, range);
  for (;;) {
    Points<D - 1> pts(points);
    for (auto& p : pts)
      for (auto& x : p) x = coord(rng);
    try {
      return cone_of<D, Exact>(pts);
    } catch (const Error&) {
    }
  }
}

// The count, the lattice by definition and the reference agree, face by
// face for the lattice; the cone passes the validator, lattice included.
template <std::size_t D, class K>
void check_against_reference(const Cone<D, K>& c) {
  const auto ref = reference_levels(c);
  const FVector expect = f_vector_of(ref);
  CHECK(f_vector(c) == expect);
  const FaceLattice l = face_lattice(c);
  REQUIRE(l.levels.size() == ref.size());
  for (std::size_t k = 0; k < ref.size(); ++k) CHECK(sorted_faces(l.levels[k]) == sorted_faces(ref[k]));
  CHECK(euler_sum(expect) == euler_expected(D - 1));
  const auto r = validate(c, true);
  INFO((r.ok() ? "" : r.problems.front()));
  CHECK(r.ok());
}

template <std::size_t D>
void check_random_polytopes(std::mt19937_64& rng, std::size_t count) {
  for (std::size_t t = 0; t < count; ++t) {
    const std::size_t points = D + 1 + t % (3 * D);
    INFO("D = " << D << ", " << points << " points");
    check_against_reference(random_cone<D>(rng, points, t % 2 ? 2 : 20));
  }
}

template <std::size_t n>
void check_minimal_polytopes(std::size_t count) {
  std::mt19937_64 rng(31 + n);
  for (nvis::testing::Kind kind : nvis::testing::all_kinds)
    for (std::size_t t = 0; t < count; ++t) {
      const auto [A, B] = nvis::testing::make_faces<Exact, n>(rng, kind, t % 2);
      for (const auto& c : minimal_polytope<Exact, n>(A, B).polytopes()) {
        INFO("n = " << n << ", kind " << static_cast<int>(kind) << ", " << c.num_vertices() << " vertices, "
                    << c.num_facets() << " facets");
        check_against_reference(c);
      }
    }
}

}  // namespace

TEST_CASE("f-vectors of simplices of dimension 1 to 14") {
  check_simplices(std::make_index_sequence<14>{});
}

// Up to 512 vertices (every word width of the count); the lattice by
// definition on the smaller ones.
TEST_CASE("f-vectors of cubes of dimension 2 to 9") {
  check_cubes(std::make_index_sequence<8>{});
}

TEST_CASE("f-vectors of cross-polytopes of dimension 2 to 12") {
  check_cross_polytopes(std::make_index_sequence<11>{});
}

// Delta_7 x Delta_7 has 64 vertices, a full word; pyramids are neither
// simple nor simplicial.
TEST_CASE("f-vectors of products of simplices and of pyramids") {
  check_closed_form<9>(product_points<4, 4>(), product_f(simplex_f(4), simplex_f(4)));
  check_closed_form<8>(product_points<2, 5>(), product_f(simplex_f(2), simplex_f(5)));
  check_closed_form<15>(product_points<7, 7>(), product_f(simplex_f(7), simplex_f(7)), false);
  check_closed_form<15>(product_points<1, 13>(), product_f(simplex_f(1), simplex_f(13)), false);
  check_closed_form<7>(pyramid_points<5>(cube_points<5>()), pyramid_f(cube_f(5)));
  check_closed_form<7>(pyramid_points<5>(cross_points<5>()), pyramid_f(cross_f(5)));
  check_closed_form<10>(pyramid_points<8>(pyramid_points<7>(cube_points<7>())),
                        pyramid_f(pyramid_f(cube_f(7))), false);
}

// 1,024 vertices: past the count's widths, the f-vector comes from the
// lattice by definition.
TEST_CASE("f-vector of the 10-cube, from the lattice", "[slow]") {
  check_closed_form<11>(cube_points<10>(), cube_f(10), false);
}

TEST_CASE("f-vectors of the 13- and 14-dimensional cross-polytopes", "[slow]") {
  check_closed_form<14>(cross_points<13>(), cross_f(13), false);
  check_closed_form<15, Filtered>(cross_points<14>(), cross_f(14), false);
}

TEST_CASE("count, lattice and reference agree on random polytopes") {
  std::mt19937_64 rng(5);
  check_random_polytopes<3>(rng, 20);
  check_random_polytopes<4>(rng, 20);
  check_random_polytopes<5>(rng, 20);
  check_random_polytopes<6>(rng, 12);
  check_random_polytopes<7>(rng, 8);
  check_random_polytopes<8>(rng, 6);
  check_random_polytopes<10>(rng, 3);
}

// Grid points lifted to the paraboloid are all vertices (121 and 125 of
// them: two words), and the grid's concyclic points make faces that are not
// simplices.
TEST_CASE("count, lattice and reference agree on lifted grids") {
  Points<3> plane;
  for (int x = -5; x <= 5; ++x)
    for (int y = -5; y <= 5; ++y) plane.push_back({x, y, x * x + y * y});
  check_against_reference(cone_of<4, Exact>(plane));
  Points<4> space;
  for (int x = -2; x <= 2; ++x)
    for (int y = -2; y <= 2; ++y)
      for (int z = -2; z <= 2; ++z) space.push_back({x, y, z, x * x + y * y + z * z});
  check_against_reference(cone_of<5, Exact>(space));
}

TEST_CASE("count, lattice and reference agree on minimal polytopes, n = 2 and 3") {
  check_minimal_polytopes<2>(4);
  check_minimal_polytopes<3>(2);
}

TEST_CASE("count, lattice and reference agree on minimal polytopes, n = 4", "[slow]") {
  check_minimal_polytopes<4>(1);
}

// Two random 4-simplices in parallel hyperplanes (about 16,000 facets and
// 5.5 million faces, beyond the reference): Euler's relation, the vertices,
// the edges of the adjacency test, the facets, and the ridges of the dual
// adjacency test (two facets meet in a ridge iff no third holds their
// common vertices).
TEST_CASE("f-vector of two random 4-simplices: Euler, edges and ridges", "[slow]") {
  std::mt19937_64 rng(3);
  std::uniform_int_distribution<int> coord(-1024, 1024);
  std::vector<Point<5>> a(5), b(5);
  for (auto* face : {&a, &b})
    for (auto& p : *face) {
      for (std::size_t i = 0; i < 4; ++i) p[i] = coord(rng) / 1024.0;
      p[4] = face == &a ? 0 : 1;
    }
  const auto mp = minimal_polytope<Filtered, 5>(make_face<Filtered, 5>(a), make_face<Filtered, 5>(b));
  const auto cones = mp.polytopes();
  REQUIRE(cones.size() == 1);
  const auto& c = cones[0];
  const FVector f = f_vector(c);
  REQUIRE(f.size() == 14);
  CHECK(euler_sum(f) == euler_expected(14));
  CHECK(f[0] == c.num_vertices());
  CHECK(f[1] == c.edges().size());
  CHECK(f[13] == c.num_facets());
  std::vector<std::uint32_t> all(c.num_facets());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<std::uint32_t>(i);
  CHECK(f[12] == combinatorial_edges(facet_vertex_sets(c), all, 13).size());
}
