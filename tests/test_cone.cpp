// Cones of the line space: hull, split, lattice and validator, on every
// certified kernel, with Filtered and Exact required to agree exactly.
#include <algorithm>
#include <catch2/catch.hpp>
#include <random>

#include "nvis/geometry/line_space.hpp"
#include "nvis/kernels/kernels.hpp"
#include "nvis/polytope/lattice.hpp"
#include "nvis/polytope/split.hpp"
#include "nvis/testing/error_rule.hpp"
#include "nvis/testing/validate.hpp"

using namespace nvis;

namespace {

// The standard simplex conv(0, e_1, ..., e_(n-1)) at x_n = h.
template <std::size_t n>
std::vector<HPoint<n>> standard_simplex(double h) {
  std::vector<HPoint<n>> pts;
  for (std::size_t i = 0; i < n; ++i) {
    Point<n> p{};
    if (i > 0) p[i - 1] = 1;
    p[n - 1] = h;
    pts.push_back(homogeneous<n>(p));
  }
  return pts;
}

template <class K, std::size_t n>
std::vector<typename K::template Vec<line_space_dim<n>>> simplex_lines() {
  std::vector<typename K::template Vec<line_space_dim<n>>> g;
  for (const auto& a : standard_simplex<n>(0))
    for (const auto& b : standard_simplex<n>(1)) g.push_back(line_vec<K, n>(a, b));
  return g;
}

template <class K, std::size_t D>
typename K::template Vec<D> random_vec(std::mt19937& rng, int range) {
  std::uniform_int_distribution<int> d(-range, range);
  std::array<double, D> a;
  for (auto& x : a) x = d(rng);
  return K::template make_vec<D>([a](auto tag) {
    using T = typename decltype(tag)::type;
    std::array<T, D> r;
    for (std::size_t i = 0; i < D; ++i) r[i] = T(a[i]);
    return r;
  });
}

}  // namespace

TEST_CASE("hull of a square cone") {
  std::vector<Exact::Vec<3>> g;
  for (int sx : {-1, 1})
    for (int sy : {-1, 1}) {
      const double x = sx, y = sy;
      g.push_back(Exact::make_vec<3>([x, y](auto tag) {
        using T = typename decltype(tag)::type;
        return std::array<T, 3>{T(x), T(y), T(1)};
      }));
    }
  g.push_back(g[0]);  // duplicate, dropped
  const auto c = Cone<3, Exact>::hull(g);
  CHECK(c.num_vertices() == 4);
  CHECK(c.num_facets() == 4);
  CHECK(c.edges().size() == 4);
  const auto r = validate(c, true);
  INFO((r.ok() ? "" : r.problems.front()));
  CHECK(r.ok());
  CHECK(r.f_vector == std::vector<std::size_t>{4, 4});
}

using nvis_test::rule_of;

// Regression: edges() and the split size their bit rows by the facet count,
// so a cone built by hand with an incidence past its facets wrote out of
// bounds there (found in review). The constructors now refuse it by name.
TEST_CASE("a hand-built cone with an incidence or edge out of range is refused, not read out of bounds") {
  const auto c = Cone<3, Exact>::hull(simplex_lines<Exact, 2>());
  auto past = c.incidence();
  past[0].insert(c.num_facets() + 70);
  CHECK(rule_of([&] { Cone<3, Exact>(c.vertices(), c.facets(), past); }) == "cone.incidence");
  CHECK(rule_of([&] { Cone<3, Exact>(c.vertices(), c.facets(), past, c.edges()); }) == "cone.incidence");
  auto fewer = c.incidence();
  fewer.pop_back();
  CHECK(rule_of([&] { Cone<3, Exact>(c.vertices(), c.facets(), fewer); }) == "cone.incidence");
  const std::vector<Edge> bad{{0, static_cast<std::uint32_t>(c.num_vertices())}};
  CHECK(rule_of([&] { Cone<3, Exact>(c.vertices(), c.facets(), c.incidence(), bad); }) == "cone.edge");
  auto last = c.incidence();
  last[0].insert(c.num_facets() - 1);
  CHECK(rule_of([&] { Cone<3, Exact>(c.vertices(), c.facets(), last); }) == "no error");
}

TEST_CASE("minimal polytope of two standard triangles: f-vector (9,30,47,36,12)") {
  const auto c = Cone<6, Filtered>::hull(simplex_lines<Filtered, 3>());
  const auto r = validate(c, true);
  INFO((r.ok() ? "" : r.problems.front()));
  REQUIRE(r.ok());
  CHECK(r.f_vector == std::vector<std::size_t>{9, 30, 47, 36, 12});
}

TEST_CASE("minimal polytope of two standard tetrahedra: its f-vector") {
  const auto c = Cone<10, Filtered>::hull(simplex_lines<Filtered, 4>());
  const auto r = validate(c, true);
  INFO((r.ok() ? "" : r.problems.front()));
  REQUIRE(r.ok());
  CHECK(r.f_vector == std::vector<std::size_t>{16, 108, 406, 940, 1392, 1316, 760, 240, 32});
}

TEST_CASE("split chains: both parts valid, Filtered and Exact identical") {
  std::mt19937 rng(7);
  auto cf = Cone<6, Filtered>::hull(simplex_lines<Filtered, 3>());
  auto ce = Cone<6, Exact>::hull(simplex_lines<Exact, 3>());
  for (int step = 0; step < 30; ++step) {
    std::mt19937 r2 = rng;
    const auto hf = random_vec<Filtered, 6>(rng, 3);
    const auto he = random_vec<Exact, 6>(r2, 3);
    auto sf = split(cf, hf);
    auto se = split(ce, he);
    REQUIRE(sf.positive.has_value() == se.positive.has_value());
    REQUIRE(sf.negative.has_value() == se.negative.has_value());
    for (auto* part : {&sf.positive, &sf.negative})
      if (*part) {
        const auto rep = validate(**part);
        INFO((rep.ok() ? "" : rep.problems.front()));
        REQUIRE(rep.ok());
      }
    // Follow the larger part so the chain stays interesting.
    const bool pos =
        sf.positive && (!sf.negative || sf.positive->num_vertices() >= sf.negative->num_vertices());
    auto& nf = pos ? sf.positive : sf.negative;
    auto& ne = pos ? se.positive : se.negative;
    REQUIRE(nf->num_vertices() == ne->num_vertices());
    REQUIRE(nf->num_facets() == ne->num_facets());
    REQUIRE(nf->edges() == ne->edges());
    for (std::size_t v = 0; v < nf->num_vertices(); ++v) REQUIRE(nf->facets_of(v) == ne->facets_of(v));
    cf = *nf;
    ce = *ne;
  }
  const auto r = validate(ce, true);
  INFO((r.ok() ? "" : r.problems.front()));
  CHECK(r.ok());
}

namespace {

// A part's vertices by their facet sets, sorted: vertex order depends on
// the order the crossing edges are found in, the facets' order does not.
template <std::size_t D, class K>
std::vector<std::vector<std::size_t>> incidence_rows(const Cone<D, K>& c) {
  std::vector<std::vector<std::size_t>> rows;
  for (std::size_t v = 0; v < c.num_vertices(); ++v) {
    rows.emplace_back();
    c.facets_of(v).for_each([&](std::size_t f) { rows.back().push_back(f); });
  }
  std::sort(rows.begin(), rows.end());
  return rows;
}

template <std::size_t D, class K>
Cone<D, K> with_derived_edges(const Cone<D, K>& c) {
  return Cone<D, K>(c.vertices(), c.facets(), c.incidence(), c.edges());
}

template <std::size_t n>
void check_stored_and_derived_edges_agree(unsigned seed) {
  constexpr std::size_t D = line_space_dim<n>;
  std::mt19937 rng(seed);
  auto c = Cone<D, Exact>::hull(simplex_lines<Exact, n>());
  for (int step = 0; step < 8; ++step) {
    const auto h = random_vec<Exact, D>(rng, 3);
    const auto lazy = split(c, h), stored = split(with_derived_edges(c), h);
    REQUIRE(lazy.positive.has_value() == stored.positive.has_value());
    REQUIRE(lazy.negative.has_value() == stored.negative.has_value());
    for (const bool pos : {true, false}) {
      const auto& a = pos ? lazy.positive : lazy.negative;
      const auto& b = pos ? stored.positive : stored.negative;
      if (!a) continue;
      REQUIRE(a->num_facets() == b->num_facets());
      REQUIRE(incidence_rows(*a) == incidence_rows(*b));
      REQUIRE(a->edges().size() == b->edges().size());
    }
    const auto& next = lazy.positive && (!lazy.negative || lazy.positive->num_vertices() <= 60)
                           ? lazy.positive
                           : lazy.negative;
    if (!next) break;
    c = *next;
  }
  const auto r = validate(c, D <= 10);
  INFO((r.ok() ? "" : r.problems.front()));
  CHECK(r.ok());
}

}  // namespace

// A split finds the edges it cuts among the stored edges, or, when the
// cone does not store them (every split part for D >= 4), as the adjacent
// pairs of a positive and a negative vertex: both must give the same parts.
TEST_CASE("split: crossing edges from stored and from derived edges give the same parts") {
  check_stored_and_derived_edges_agree<3>(21);
  check_stored_and_derived_edges_agree<4>(22);
}

// The word-wise adjacency test (one AND per common facet over the vertices'
// bit rows, adjacency.hpp) against its definition, on random incidences
// with more than 64 vertices and facets (several words per row): u, w are
// adjacent iff they share at least min_common facets and no third vertex
// lies on all of them.
TEST_CASE("combinatorial_edges is the adjacency test's definition") {
  std::mt19937 rng(11);
  for (const std::size_t facets : {5u, 70u, 130u})
    for (const double density : {0.3, 0.7, 0.95}) {
      const std::size_t vertices = 90;
      std::bernoulli_distribution on_facet(density);
      std::vector<IndexSet> on(vertices, IndexSet(facets));
      std::vector<std::vector<bool>> inc(vertices, std::vector<bool>(facets));
      for (std::size_t v = 0; v < vertices; ++v)
        for (std::size_t f = 0; f < facets; ++f)
          if ((inc[v][f] = on_facet(rng))) on[v].insert(f);
      std::vector<std::uint32_t> among;
      for (std::uint32_t v = 0; v < vertices; v += 1 + v % 2) among.push_back(v);
      const std::size_t min_common = 3;
      std::vector<Edge> expect;
      for (std::size_t a = 0; a < among.size(); ++a)
        for (std::size_t b = a + 1; b < among.size(); ++b) {
          const auto u = among[a], w = among[b];
          std::size_t common = 0;
          for (std::size_t f = 0; f < facets; ++f) common += inc[u][f] && inc[w][f];
          bool blocked = false;
          for (auto z : among) {
            bool covers = z != u && z != w;
            for (std::size_t f = 0; f < facets && covers; ++f)
              covers = !(inc[u][f] && inc[w][f]) || inc[z][f];
            blocked = blocked || covers;
          }
          if (common >= min_common && !blocked) expect.push_back({u, w});
        }
      CHECK(combinatorial_edges(on, among, min_common) == expect);
    }
}

// Regression: with no common constraint (early double-description steps,
// where min_common = pointed dimension - 2 = 0) the word-wise test started
// from all-ones words, so bits past the last ray counted as third rays and
// two lone rays were never adjacent; minimal_polytope then lost facets.
TEST_CASE("two rays with no common constraint and no third ray are adjacent") {
  const std::vector<IndexSet> on{IndexSet(4), IndexSet(4)};
  CHECK(combinatorial_edges(on, {0, 1}, 0) == std::vector<Edge>{{0, 1}});
  const std::vector<IndexSet> three{IndexSet(4), IndexSet(4), IndexSet(4)};
  CHECK(combinatorial_edges(three, {0, 1, 2}, 0).empty());
}
