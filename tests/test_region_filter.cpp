// The interval filter of the from-point query (visibility/region/region_filter.hpp)
// against the kernel's own descent (RegionQuery with canonical output, which
// never runs the filter): the same visible pieces, with the same vertices up
// to rounding, on random scenes, on meshes whose triangles share edges (one
// hyperplane for two occluders), and at points where signs vanish exactly,
// where the filter must decline rather than guess. Seeds are printed; set
// NVIS_TEST_ITERATIONS for longer runs.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>
#include <random>

#include "cases_ran.hpp"
#include "nvis/instances.hpp"
#include "nvis/kernels/kernels.hpp"
#include "nvis/testing/visibility_scenes.hpp"
#include "nvis/visibility/region/region.hpp"
#include "nvis/visibility/tree/build.hpp"

using namespace nvis;
using vis_test::Pts;

namespace {

std::size_t iterations(std::size_t fallback) {
  const char* s = std::getenv("NVIS_TEST_ITERATIONS");
  return s && *s ? static_cast<std::size_t>(std::strtoull(s, nullptr, 10)) : fallback;
}

bool close(const Point<3>& a, const Point<3>& b) {
  for (std::size_t i = 0; i < 3; ++i)
    if (std::fabs(a[i] - b[i]) > 1e-9 * (1 + std::fabs(a[i]))) return false;
  return true;
}

// Every vertex of one piece is a vertex of the other (pieces are convex
// polygons, listed in the same order by both descents).
bool same_piece(const std::vector<Point<3>>& a, const std::vector<Point<3>>& b) {
  if (a.size() != b.size()) return false;
  for (const auto& v : a) {
    bool found = false;
    for (const auto& w : b) found = found || close(v, w);
    if (!found) return false;
  }
  return true;
}

// Compares the two descents at p; true when the filter was certain.
template <class K>
bool agree_at(const RegionQuery<K, 3>& fast, const RegionQuery<K, 3>& slow, const Point<3>& p) {
  const auto f = fast.query(p), e = slow.query(p);
  REQUIRE(f.regions.size() == e.regions.size());
  for (std::size_t i = 0; i < f.regions.size(); ++i) CHECK(same_piece(f.regions[i], e.regions[i]));
  CHECK(f.fraction == Approx(e.fraction).margin(1e-12));
  return fast.filter()->visible(p).has_value();
}

Point<3> on_plane(std::mt19937_64& rng, double lo, double hi, double z) {
  std::uniform_real_distribution<double> u(lo, hi);
  return {u(rng), u(rng), z};
}

// Random triangles between heights 0.2 and 0.8 over the unit square.
Pts<3> random_triangle(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> z(0.2, 0.8);
  const double h = z(rng);
  Pts<3> t;
  for (int k = 0; k < 3; ++k) t.push_back(on_plane(rng, -0.2, 1.2, h + 0.1 * z(rng)));
  return t;
}

// A 3 x 3 grid of squares at height 0.5, each cut into two triangles: its
// triangles share edges, and the shared edges' hyperplanes are stored once.
std::vector<Pts<3>> mesh_with_holes(std::mt19937_64& rng) {
  std::vector<Pts<3>> out;
  std::bernoulli_distribution keep(0.6);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const double x = 0.3 * i, y = 0.3 * j, d = 0.3, h = 0.5;
      if (keep(rng)) out.push_back({{x, y, h}, {x + d, y, h}, {x + d, y + d, h}});
      if (keep(rng)) out.push_back({{x, y, h}, {x + d, y + d, h}, {x, y + d, h}});
    }
  return out;
}

template <class K>
void check_scene(const std::vector<Pts<3>>& occ, std::uint64_t seed, std::size_t points) {
  const Pts<3> A = vis_test::slab_face<3>(0, 1, 0), B = vis_test::slab_face<3>(0, 1, 1);
  const auto s = build_visibility<K, 3>(A, B, occ);
  const RegionQuery<K, 3> fast(s), slow(s, true);
  REQUIRE(fast.filter() != nullptr);
  REQUIRE(slow.filter() == nullptr);
  std::mt19937_64 rng(seed);
  std::size_t certain = 0;
  for (std::size_t i = 0; i < points; ++i) certain += agree_at(fast, slow, on_plane(rng, 0, 1, 1));
  CHECK(certain == points);  // exact zeros are decided, not declined
}

}  // namespace

TEMPLATE_TEST_CASE("the interval filter gives the descent's pieces on random scenes", "", Filtered, Exact) {
  const std::uint64_t seed = 20261214;
  INFO("seed " << seed << ", kernel " << TestType::name);
  std::mt19937_64 rng(seed);
  const std::size_t scenes = iterations(6);
  for (std::size_t k = 0; k < scenes; ++k) {
    std::vector<Pts<3>> occ;
    const std::size_t m = 1 + k % 5;
    for (std::size_t i = 0; i < m; ++i) occ.push_back(random_triangle(rng));
    INFO("scene " << k);
    check_scene<TestType>(occ, seed + k, 40);
  }
  nvis_test::require_ran(scenes, "random scenes");
}

TEST_CASE("the interval filter on a mesh whose triangles share edges") {
  std::mt19937_64 rng(7);
  for (int k = 0; k < 3; ++k) {
    INFO("seed 7, mesh " << k);
    check_scene<Filtered>(mesh_with_holes(rng), 100 + k, 40);
  }
}

TEST_CASE("the interval filter declines where a sign vanishes, and the query stays exact") {
  // p is a vertex of the occluder (region.hpp's degenerate branch: the
  // occluder's flats through p vanish on every line through p), and q lies
  // on the hyperplane spanned by p and an edge of a second occluder.
  const Pts<3> A = vis_test::slab_face<3>(0, 1, 0), B = vis_test::slab_face<3>(0, 1, 1);
  const Point<3> p{0.25, 0.5, 1};
  const Pts<3> touching = {p, {0.5, 0.5, 0.5}, {0.25, 0.75, 0.5}};
  const Pts<3> square = {{0.5, 0, 0.5}, {1, 0, 0.5}, {1, 1, 0.5}, {0.5, 1, 0.5}};
  const auto s = build_visibility<Filtered, 3>(A, B, {touching, square});
  const RegionQuery<Filtered, 3> fast(s), slow(s, true);
  CHECK_FALSE(fast.filter()->visible(p).has_value());
  agree_at(fast, slow, p);
  // From (0, 0.5, 1) the plane through the square's edge x = 0.5 meets A
  // in the line x = 1, the boundary of A: a vertex of A has a zero sign.
  const Point<3> q{0, 0.5, 1};
  CHECK(agree_at(fast, slow, q));
}
