// The visibility structure and the visibility query:
// hand-built scenes with known answers in every n, witnesses checked
// exactly, and random segments judged independently against the leaves.
#include <catch2/catch.hpp>
#include <random>
#include <string>

#include "nvis/instances.hpp"
#include "nvis/kernels/kernels.hpp"
#include "nvis/testing/visibility_scenes.hpp"
#include "nvis/visibility/region/region.hpp"
#include "nvis/visibility/tree/locate.hpp"
#include "nvis/visibility/visibility.hpp"

using namespace nvis;
using vis_test::Pts;

namespace {

// A witness: its line stabs both faces' interiors and the judge agrees.
template <class K, std::size_t n>
void check_witness(const Segment<n>& w, const VisibilityStructure<K, n>& s, int occluded) {
  CHECK(stabs<Exact, n>(w.a, w.b, s.shaft.A) == Stab::Interior);
  CHECK(stabs<Exact, n>(w.a, w.b, s.shaft.B) == Stab::Interior);
  std::vector<Face<n>> occ;
  for (const auto& o : s.occluder_points) occ.push_back(make_face<Exact, n>(o));
  CHECK(vis_test::judge<Exact, n>(w.a, w.b, occ) == occluded);
}

template <class K, std::size_t n>
Visibility answer(const Pts<n>& a, const Pts<n>& b, const std::vector<Pts<n>>& occ) {
  const auto s = build_visibility<K, n>(a, b, occ);
  const auto r = visibility(s);
  if (r.visible) check_witness<K, n>(*r.visible, s, 0);
  if (r.occluded) check_witness<K, n>(*r.occluded, s, 1);
  CHECK(r.visible.has_value() == (r.visibility != Visibility::None));
  CHECK(r.occluded.has_value() == (r.visibility != Visibility::Full));
  return r.visibility;
}

template <class K, std::size_t n>
void hand_built() {
  const Pts<n> A = vis_test::slab_face<n>(0, 1, 0), B = vis_test::slab_face<n>(0, 1, 1);
  const double big = 3;
  // Catch tells sections apart by name and line, so a second call of this
  // template in one test case would skip them all: the name carries n and K.
  const std::string at = " (n = " + std::to_string(n) + ", " + K::name + ")";
  SECTION(std::string("zero occluders: full") + at) {
    CHECK(answer<K, n>(A, B, {}) == Visibility::Full);
  }
  SECTION(std::string("an occluder covering the shaft: none") + at) {
    CHECK(answer<K, n>(A, B, {vis_test::slab_face<n>(-big, big, 0.5)}) == Visibility::None);
  }
  SECTION(std::string("a small occluder in the middle: partial") + at) {
    CHECK(answer<K, n>(A, B, {vis_test::slab_face<n>(0.4, 0.5, 0.5)}) == Visibility::Partial);
  }
  SECTION(std::string("occluders outside the shaft or behind a face: full") + at) {
    const auto outside = vis_test::shifted<n>(vis_test::slab_face<n>(0, 1, 0.5), 0, 5);
    const auto behind_a = vis_test::slab_face<n>(-big, big, -0.5);
    const auto behind_b = vis_test::slab_face<n>(-big, big, 1.5);
    CHECK(answer<K, n>(A, B, {outside, behind_a, behind_b}) == Visibility::Full);
  }
  SECTION(std::string("an occluder coplanar with A or B occludes nothing") + at) {
    CHECK(answer<K, n>(A, B, {vis_test::slab_face<n>(-big, big, 0), vis_test::slab_face<n>(-big, big, 1)}) ==
          Visibility::Full);
  }
  SECTION(std::string("an occluder crossing A's plane blocks only the part between the faces") + at) {
    // The same big slab would hide everything at 0.5; spanning -0.5 .. 0.25
    // along the last axis (a vertical wall would be another test) is modelled by two
    // pieces: the half behind A is culled, the half in front still covers.
    CHECK(answer<K, n>(A, B,
                       {vis_test::slab_face<n>(-big, big, -0.5), vis_test::slab_face<n>(-big, big, 0.25)}) ==
          Visibility::None);
  }
}

}  // namespace

TEST_CASE("visibility of hand-built scenes, n = 2, 3 (Filtered, Exact)") {
  hand_built<Filtered, 2>();
  hand_built<Exact, 2>();
  hand_built<Filtered, 3>();
  hand_built<Exact, 3>();
}

TEST_CASE("visibility of hand-built scenes, n = 4, 5 (Filtered)") {
  hand_built<Filtered, 4>();
  hand_built<Filtered, 5>();
}

namespace {

// Random segments from A to B: the leaf holding each must carry the label
// the independent judge gives it.
template <class K, std::size_t n>
void agree_with_judge(const Pts<n>& a, const Pts<n>& b, const std::vector<Pts<n>>& occ, std::size_t samples,
                      std::uint64_t seed) {
  const auto s = build_visibility<K, n>(a, b, occ);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  const auto random_in = [&](const Pts<n>& f) {
    std::vector<double> w(f.size());
    double t = 0;
    for (auto& x : w) t += (x = u(rng) + 1e-3);
    Point<n> p{};
    for (std::size_t i = 0; i < f.size(); ++i)
      for (std::size_t k = 0; k < n; ++k) p[k] += f[i][k] * (w[i] / t);
    return p;
  };
  std::size_t checked = 0, occluded = 0;
  for (std::size_t i = 0; i < samples; ++i) {
    const Point<n> pa = random_in(a), pb = random_in(b);
    // The rounded points may leave the planes; the judge and the structure
    // see the same segment, so that does not matter unless the plane is
    // axis-aligned (it is, in these scenes).
    const int j = vis_test::judge<Exact, n>(pa, pb, s.occluders);
    if (j < 0) continue;
    const auto l = locate(s, line_vec<K, n>(homogeneous<n>(pa), homogeneous<n>(pb)));
    if (!l) continue;
    ++checked;
    occluded += j;
    INFO("sample " << i << " judge " << j);
    REQUIRE((*l == Label::Occluded) == (j == 1));
    REQUIRE(*l != Label::Empty);
  }
  CHECK(checked > samples / 2);
  if (checked > 100) {
    CHECK(occluded > 0);
    CHECK(occluded < checked);
  }
}

template <std::size_t n>
std::vector<Pts<n>> ring(double h) {
  // Four slabs around the hole [0.4, 0.6] in the first coordinate and
  // [0.4, 0.6] in the second (n >= 3), or two segments (n = 2).
  std::vector<Pts<n>> out;
  const auto slab = [h](std::array<double, 2> x, std::array<double, 2> y) {
    Pts<n> f;
    for (std::size_t m = 0; m < (std::size_t{1} << (n - 1)); ++m) {
      Point<n> p{};
      for (std::size_t i = 0; i + 1 < n; ++i)
        p[i] = (m >> i) & 1 ? (i == 1 ? y[1] : x[1]) : (i == 1 ? y[0] : x[0]);
      p[n - 1] = h;
      f.push_back(p);
    }
    return f;
  };
  out.push_back(slab({-3, 0.4}, {-3, 3}));
  out.push_back(slab({0.6, 3}, {-3, 3}));
  if (n >= 3) {
    out.push_back(slab({0.4, 0.6}, {-3, 0.4}));
    out.push_back(slab({0.4, 0.6}, {0.6, 3}));
  }
  return out;
}

}  // namespace

TEST_CASE("a ring of occluders leaving a hole: partial; sharing edges without a hole: none") {
  const Pts<3> A = vis_test::slab_face<3>(0, 1, 0), B = vis_test::slab_face<3>(0, 1, 1);
  auto occ = ring<3>(0.5);
  CHECK(answer<Filtered, 3>(A, B, occ) == Visibility::Partial);
  CHECK(answer<Exact, 3>(A, B, occ) == Visibility::Partial);
  // Plug the hole with a fifth slab sharing all four inner edges.
  occ.push_back(vis_test::slab_face<3>(0.4, 0.6, 0.5));
  CHECK(answer<Filtered, 3>(A, B, occ) == Visibility::None);
  const auto r2 = ring<2>(0.5);
  CHECK(answer<Filtered, 2>(vis_test::slab_face<2>(0, 1, 0), vis_test::slab_face<2>(0, 1, 1), r2) ==
        Visibility::Partial);
}

TEST_CASE("occluders exactly touching the shaft from outside occlude nothing") {
  // The shaft of two unit squares one above the other is the unit cube;
  // slabs beside it touching its sides, and one touching along an edge.
  const Pts<3> A = vis_test::slab_face<3>(0, 1, 0), B = vis_test::slab_face<3>(0, 1, 1);
  const Pts<3> side = {{1, -1, 0.2}, {1, 2, 0.2}, {1, 2, 0.8}, {1, -1, 0.8}};
  const Pts<3> flat = {{1, 0, 0.5}, {2, 0, 0.5}, {2, 1, 0.5}, {1, 1, 0.5}};
  const Pts<3> corner = {{1, 1, 0.5}, {2, 1, 0.5}, {2, 2, 0.5}, {1, 2, 0.5}};
  CHECK(answer<Filtered, 3>(A, B, {side, flat, corner}) == Visibility::Full);
  CHECK(answer<Exact, 3>(A, B, {side, flat, corner}) == Visibility::Full);
  // Touching from inside: a slab ending on the shaft's side is partial.
  const Pts<3> inside = {{0.5, 0, 0.5}, {1, 0, 0.5}, {1, 1, 0.5}, {0.5, 1, 0.5}};
  CHECK(answer<Filtered, 3>(A, B, {inside}) == Visibility::Partial);
}

TEST_CASE("an occluder whose plane separates parts of A from parts of B blocks both crossing directions") {
  // A wall in the plane x = 0.5 between the heights 0.2 and 0.8: lines from
  // A's left half to B's right half cross it one way, the others the other
  // way; both are blocked, lines staying on one side are not.
  const Pts<3> A = vis_test::slab_face<3>(0, 1, 0), B = vis_test::slab_face<3>(0, 1, 1);
  const Pts<3> wall = {{0.5, -1, 0.2}, {0.5, 2, 0.2}, {0.5, 2, 0.8}, {0.5, -1, 0.8}};
  CHECK(answer<Filtered, 3>(A, B, {wall}) == Visibility::Partial);
  agree_with_judge<Filtered, 3>(A, B, {wall}, 400, 1);
  agree_with_judge<Exact, 3>(A, B, {wall}, 200, 2);
}

TEST_CASE("random segments agree with the independent judge, n = 2..5") {
  const std::size_t samples = vis_test::env_samples(300);
  agree_with_judge<Filtered, 2>(
      vis_test::slab_face<2>(0, 1, 0), vis_test::slab_face<2>(0, 1, 1),
      {vis_test::slab_face<2>(0.3, 0.5, 0.5), vis_test::slab_face<2>(0.45, 0.9, 0.7)}, samples, 3);
  agree_with_judge<Filtered, 3>(vis_test::slab_face<3>(0, 1, 0), vis_test::slab_face<3>(0, 1, 1),
                                {vis_test::slab_face<3>(0.2, 0.6, 0.4), vis_test::slab_face<3>(0.5, 0.9, 0.6),
                                 vis_test::slab_face<3>(-3, 3, -0.5)},
                                samples, 4);
  agree_with_judge<Filtered, 4>(vis_test::slab_face<4>(0, 1, 0), vis_test::slab_face<4>(0, 1, 1),
                                {vis_test::slab_face<4>(0.2, 0.8, 0.5)}, samples, 5);
  agree_with_judge<Filtered, 5>(vis_test::slab_face<5>(0, 1, 0), vis_test::slab_face<5>(0, 1, 1),
                                {vis_test::slab_face<5>(0.0, 0.8, 0.5)}, samples / 2, 6);
}

TEST_CASE("Filtered and Exact build the same tree") {
  const Pts<3> A = vis_test::slab_face<3>(0, 1, 0), B = vis_test::slab_face<3>(0.25, 1.5, 1);
  const std::vector<Pts<3>> occ = {vis_test::slab_face<3>(0.2, 0.6, 0.4),
                                   vis_test::slab_face<3>(0.5, 0.9, 0.6),
                                   {{0.5, -1, 0.2}, {0.5, 2, 0.2}, {0.5, 2, 0.8}, {0.5, -1, 0.8}}};
  const auto f = build_visibility<Filtered, 3>(A, B, occ);
  const auto e = build_visibility<Exact, 3>(A, B, occ);
  REQUIRE(f.nodes.size() == e.nodes.size());
  for (std::size_t i = 0; i < f.nodes.size(); ++i) {
    CHECK(f.nodes[i].plane == e.nodes[i].plane);
    CHECK(f.nodes[i].label == e.nodes[i].label);
  }
}

namespace {

// The six faces of the box [0.3, 0.7]^2 x [0.4, 0.6] between A and B: each
// edge is shared by two faces, with opposite orientations (plane_table.hpp).
std::vector<Pts<3>> box_faces() {
  const double lo[3] = {0.3, 0.3, 0.4}, hi[3] = {0.7, 0.7, 0.6};
  std::vector<Pts<3>> out;
  for (std::size_t axis = 0; axis < 3; ++axis)
    for (const double at : {lo[axis], hi[axis]}) {
      const std::size_t u = (axis + 1) % 3, v = (axis + 2) % 3;
      Pts<3> f;
      for (const auto& [a, b] : {std::pair{lo[u], lo[v]}, {hi[u], lo[v]}, {hi[u], hi[v]}, {lo[u], hi[v]}}) {
        Point<3> p{};
        p[axis] = at;
        p[u] = a;
        p[v] = b;
        f.push_back(p);
      }
      out.push_back(f);
    }
  return out;
}

}  // namespace

TEST_CASE("a hyperplane shared by occluders (a common edge) is stored once, and the tree stays right") {
  const Pts<3> A = vis_test::slab_face<3>(0, 1, 0), B = vis_test::slab_face<3>(0, 1, 1);
  const auto s = build_visibility<Filtered, 3>(A, B, box_faces());
  for (std::size_t i = 0; i < s.planes.size(); ++i)
    for (std::size_t j = i + 1; j < s.planes.size(); ++j) {
      bool parallel = true;
      for (std::size_t a = 0; a < 6; ++a)
        for (std::size_t b = a + 1; b < 6; ++b)
          parallel =
              parallel && Exact::sign_apply(
                              [a, b](auto, const auto& x, const auto& y) {
                                using T = std::decay_t<decltype(x[0])>;
                                return T(x[a] * y[b] - x[b] * y[a]);
                              },
                              Filtered::exact(s.planes[i]), Filtered::exact(s.planes[j])) == Sign::Zero;
      INFO("planes " << i << " and " << j);
      CHECK_FALSE(parallel);
    }
  agree_with_judge<Filtered, 3>(A, B, box_faces(), 300, 7);
  agree_with_judge<Exact, 3>(A, B, box_faces(), 100, 8);
}

TEST_CASE("the insertion order changes the tree, not the answers") {
  const Pts<3> A = vis_test::slab_face<3>(0, 1, 0), B = vis_test::slab_face<3>(0, 1, 1);
  auto occ = box_faces();
  occ.insert(occ.begin(), vis_test::slab_face<3>(0.1, 0.2, 0.3));  // small, first in the input
  occ.push_back(vis_test::slab_face<3>(-3, 0.35, 0.8));            // big, last
  BuildOptions unordered;
  unordered.order = false;
  const auto a = build_visibility<Filtered, 3>(A, B, occ),
             b = build_visibility<Filtered, 3>(A, B, occ, unordered);
  CHECK(visibility(a).visibility == visibility(b).visibility);
  for (const Point<3> p : {Point<3>{0.5, 0.5, 1}, Point<3>{0.1, 0.9, 1}, Point<3>{0.8, 0.2, 1}})
    CHECK(visible_region(a, p, true).fraction == Approx(visible_region(b, p, true).fraction).margin(1e-12));
  CHECK(a.stats.inner_nodes <= b.stats.inner_nodes);
}
