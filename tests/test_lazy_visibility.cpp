// Lazy trees (visibility/tree/lazy.hpp), collapsed trees (collapse.hpp) and the
// walk of pending leaves, against references that do not share their code:
// the whole tree's descent in the kernel (RegionQuery without its interval
// filter), and exact segment tests of CGAL's kernel on the input doubles
// (do_intersect of a segment and a triangle), which use no line space.
// Scenes: a light over a receiver at z = 0, so that points drawn on the
// receiver lie on its plane exactly, and a height field of triangles in
// between, whose edges share vertices and lines as a scanned mesh's do.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <vector>

#include "nvis/instances.hpp"
#include "nvis/kernels/kernels.hpp"
#include "nvis/testing/inputs.hpp"
#include "nvis/visibility/tree/collapse.hpp"
#include "nvis/visibility/tree/lazy.hpp"

using namespace nvis;
using K = Filtered;
using Points = std::vector<Point<3>>;

namespace {

struct Scene {
  Points a, b;
  std::vector<Points> occluders;
};

// A light at z = 2 (or, with `standing`, a light crossing the receiver's
// plane: two shaft pieces) over the unit square at z = 0, and an m x m
// height field around z = 1 with some cells left out.
Scene height_field(gen::Rng& rng, bool standing) {
  Scene s;
  s.a = standing ? Points{{-2, -0.5, -0.6}, {-2, 1.5, -0.6}, {-2, 1.5, 2}, {-2, -0.5, 2}}
                 : Points{{-0.6, -0.6, 2}, {0.9, -0.6, 2}, {0.9, 0.9, 2}, {-0.6, 0.9, 2}};
  s.b = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  const int m = 6;
  std::vector<Point<3>> v;
  for (int i = 0; i <= m; ++i)
    for (int j = 0; j <= m; ++j)
      v.push_back({-0.5 + 2.0 * i / m, -0.5 + 2.0 * j / m, 1 + gen::uniform(rng, -0.25, 0.25)});
  const auto at = [&](int i, int j) { return v[std::size_t(i * (m + 1) + j)]; };
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < m; ++j) {
      if (gen::uniform(rng, 0, 1) < 0.3) continue;
      s.occluders.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      s.occluders.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    }
  return s;
}

Point<3> on_receiver(gen::Rng& rng) {
  return {gen::uniform(rng, 0, 1), gen::uniform(rng, 0, 1), 0};
}

// The area of the light in the queries' chart: what a point sees of it
// with nothing in between.
double light_area(const Scene& s) {
  const auto empty = build_visibility<K, 3>(s.a, s.b, {});
  return RegionQuery<K, 3>(empty).query_near({0.5, 0.5, 0}).volume;
}

// The visible area as the whole tree's kernel descent gives it.
double reference_area(const VisibilityStructure<K, 3>& whole, const Point<3>& p) {
  return RegionQuery<K, 3>(whole, false, false).query_near(p).volume;
}

BuildOptions nearest() {
  BuildOptions o;
  o.nearest_a = true;
  return o;
}

}  // namespace

TEST_CASE("a lazy tree grown from points answers there as the whole tree, with fewer nodes") {
  gen::Rng rng(gen::printed_seed("lazy grown", 11));
  std::size_t cases = 0;
  for (int scene = 0; scene < 6; ++scene) {
    const Scene s = height_field(rng, scene % 2 == 1);
    const auto whole = build_visibility<K, 3>(s.a, s.b, s.occluders, nearest());
    const RegionQuery<K, 3> filtered(whole);
    LazyVisibility<K, 3> lazy(s.a, s.b, s.occluders, nearest());
    const double area = light_area(s);
    for (int k = 0; k < 25; ++k, ++cases) {
      const Point<3> p = on_receiver(rng);
      const double grown = lazy.expand_near(p).volume;
      // The same cells, walked by the same filter: the same doubles.
      CHECK(grown == filtered.query_near(p).volume);
      CHECK(std::abs(grown - reference_area(whole, p)) <= 1e-12 * area);
    }
    CHECK(lazy.stats().inner_nodes <= whole.stats.inner_nodes);
    // Points the tree was not grown for: the pending leaves' blockers.
    for (int k = 0; k < 10; ++k, ++cases) {
      const Point<3> p = on_receiver(rng);
      CHECK(std::abs(lazy.query().query_near(p).volume - reference_area(whole, p)) <= 1e-12 * area);
    }
  }
  CHECK(cases > 0);
}

TEST_CASE("a root left pending answers as the whole tree, in the filter and in the kernel") {
  gen::Rng rng(gen::printed_seed("lazy root", 12));
  std::size_t cases = 0;
  for (int scene = 0; scene < 6; ++scene) {
    const Scene s = height_field(rng, scene % 2 == 1);
    const auto whole = build_visibility<K, 3>(s.a, s.b, s.occluders, nearest());
    LazyVisibility<K, 3> root(s.a, s.b, s.occluders, nearest(), false);
    root.seal();
    REQUIRE(root.stats().pending_leaves > 0);
    const RegionQuery<K, 3> kernel(root.structure(), false, false);
    const double area = light_area(s);
    for (int k = 0; k < 20; ++k, ++cases) {
      const Point<3> p = on_receiver(rng);
      const double want = reference_area(whole, p);
      CHECK(std::abs(root.query().query_near(p).volume - want) <= 1e-12 * area);
      CHECK(std::abs(kernel.query_near(p).volume - want) <= 1e-12 * area);
    }
  }
  CHECK(cases > 0);
}

TEST_CASE("collapsing the subtrees that decide nothing keeps every answer") {
  gen::Rng rng(gen::printed_seed("collapse", 13));
  std::size_t cases = 0;
  for (int scene = 0; scene < 6; ++scene) {
    const Scene s = height_field(rng, scene % 2 == 1);
    const auto whole = build_visibility<K, 3>(s.a, s.b, s.occluders, nearest());
    auto collapsed = whole;
    collapse_uniform_subtrees(collapsed);
    CHECK(collapsed.stats.inner_nodes <= whole.stats.inner_nodes);
    for (std::uint32_t id = 0; id < collapsed.nodes.size(); ++id)
      if (!collapsed.nodes[id].leaf()) CHECK((collapsed.nodes[id].pos > id && collapsed.nodes[id].neg > id));
    const RegionQuery<K, 3> filtered(collapsed), kernel(collapsed, false, false);
    const double area = light_area(s);
    for (int k = 0; k < 20; ++k, ++cases) {
      const Point<3> p = on_receiver(rng);
      const double want = reference_area(whole, p);
      CHECK(std::abs(filtered.query_near(p).volume - want) <= 1e-12 * area);
      CHECK(std::abs(kernel.query_near(p).volume - want) <= 1e-12 * area);
    }
  }
  CHECK(cases > 0);
}

namespace {

using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;

Epick::Point_3 cgal(const Point<3>& p) {
  return {p[0], p[1], p[2]};
}

// Does the segment from y to p meet an occluder (CGAL's exact predicates)?
bool blocked(const Scene& s, const Point<3>& y, const Point<3>& p) {
  const Epick::Segment_3 seg(cgal(y), cgal(p));
  for (const auto& o : s.occluders)
    if (CGAL::do_intersect(seg, Epick::Triangle_3(cgal(o[0]), cgal(o[1]), cgal(o[2])))) return true;
  return false;
}

// y's position against a convex piece in the light's plane z = 2 (x and y
// coordinates): 1 inside, -1 outside, 0 within `margin` of its boundary.
int against(const std::vector<Point<3>>& piece, const Point<3>& y, double margin) {
  int sign = 0;
  bool near = false;
  for (std::size_t i = 0; i < piece.size(); ++i) {
    const auto& u = piece[i];
    const auto& v = piece[(i + 1) % piece.size()];
    const double ex = v[0] - u[0], ey = v[1] - u[1], len = std::hypot(ex, ey);
    if (len == 0) continue;
    const double d = (ex * (y[1] - u[1]) - ey * (y[0] - u[0])) / len;
    if (std::abs(d) < margin) near = true;
    const int s = d > 0 ? 1 : -1;
    if (sign == 0) sign = s;
    if (s != sign) return -1;
  }
  return near ? 0 : 1;
}

}  // namespace

TEST_CASE("the visible pieces hold exactly the light's points whose segments miss every occluder") {
  gen::Rng rng(gen::printed_seed("lazy oracle", 14));
  std::size_t judged = 0;
  for (int scene = 0; scene < 4; ++scene) {
    const Scene s = height_field(rng, false);
    LazyVisibility<K, 3> lazy(s.a, s.b, s.occluders, nearest());
    for (int k = 0; k < 6; ++k) {
      const Point<3> p = on_receiver(rng);
      const auto pieces = lazy.expand_near(p).regions;
      for (int t = 0; t < 200; ++t) {
        const Point<3> y{gen::uniform(rng, -0.6, 0.9), gen::uniform(rng, -0.6, 0.9), 2};
        int in = -1;
        for (const auto& piece : pieces) in = std::max(in, against(piece, y, 1e-9));
        if (in == 0) continue;  // on a piece's boundary: a set of measure zero
        ++judged;
        INFO("scene " << scene << " point " << k << " sample " << t);
        CHECK((in > 0) == !blocked(s, y, p));
      }
    }
  }
  CHECK(judged > 1000);
}

TEST_CASE("a lazy tree read back from its serialization keeps its pending leaves and answers") {
  gen::Rng rng(gen::printed_seed("lazy file", 15));
  const Scene s = height_field(rng, true);
  LazyVisibility<K, 3> lazy(s.a, s.b, s.occluders, nearest());
  for (int k = 0; k < 5; ++k) lazy.expand_near(on_receiver(rng));
  const auto back = deserialize_visibility<K, 3>(serialize_visibility(lazy.structure()), false);
  CHECK(back.stats.pending_leaves == lazy.stats().pending_leaves);
  CHECK(back.stats.pending_leaves > 0);
  const RegionQuery<K, 3> q(back);
  for (int k = 0; k < 10; ++k) {
    const Point<3> p = on_receiver(rng);
    CHECK(q.query_near(p).volume == lazy.query().query_near(p).volume);
  }
}

TEST_CASE("regression: the filter's exact lines of one piece are not another piece's") {
  // A scanned mesh's triangles over one of its own (seed 'wuson' scene): the
  // light crosses the receiver's plane, so the pair has two pieces, and the
  // second piece's walk refined a vertex with the first piece's root edge 0,
  // which has the same index: the filter gave 0.995 where 0.296 is visible.
  const Points a{{-0.9, 5, -0.4}, {-0.1, 5, -0.4}, {-0.1, 5, 0.4}, {-0.9, 5, 0.4}};
  const Points b{
      {0.284402, 0.112761, 0.576404}, {0.286405, 0.079691, 0.610778}, {0.277154, 0.111693, 0.615199}};
  const std::vector<Points> occ{
      {{-0.108528, 1.304915, 0.360089}, {0, 1.3697, 0.123007}, {0, 1.337871, 0.376398}},
      {{0, 1.3697, 0.123007}, {0.108528, 1.304915, 0.360089}, {0, 1.337871, 0.376398}},
      {{0.108528, 1.304915, 0.360089}, {0, 1.3697, 0.123007}, {0.121794, 1.337687, 0.126862}},
      {{0, 1.337871, 0.376398}, {-0.093267, 1.340819, 0.537123}, {-0.108528, 1.304915, 0.360089}},
      {{-0.093267, 1.340819, 0.537123}, {0, 1.337871, 0.376398}, {0, 1.328178, 0.531584}},
      {{0, 1.337871, 0.376398}, {0.093267, 1.340819, 0.537123}, {0, 1.328178, 0.531584}},
      {{0, 1.328178, 0.531584}, {-0.078983, 1.329372, 0.67276}, {-0.093267, 1.340819, 0.537123}},
      {{0.093267, 1.340819, 0.537123}, {0, 1.337871, 0.376398}, {0.108528, 1.304915, 0.360089}}};
  const Point<3> p{0.281425730753734, 0.11043823871195046, 0.59488113500962392};
  BuildOptions input_order;
  input_order.order = false;
  LazyVisibility<K, 3> root(a, b, occ, input_order, false);
  root.seal();
  REQUIRE(root.structure().shaft.pieces.size() == 2);
  const double kernel = RegionQuery<K, 3>(root.structure(), false, false).query_near(p).volume;
  CHECK(kernel == Approx(0.295962487).epsilon(1e-8));
  CHECK(std::abs(root.query().query_near(p).volume - kernel) <= 1e-12);
}
