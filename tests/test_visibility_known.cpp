// Hand-built visibility scenes with known answers in every n = 2..5: a ring
// of box occluders leaving a hole (partial, and none once
// the hole is plugged by a box sharing all its inner boundaries), occluders
// exactly touching the shaft's boundary from outside (full) or from inside
// (partial), and an occluder exactly filling the shaft's cross-section
// (none). Every witness is checked exactly, and random segments of each
// scene, judged without the line space, must agree with their leaf.
#include <catch2/catch.hpp>
#include <random>

#include "nvis/instances.hpp"
#include "nvis/kernels/kernels.hpp"
#include "nvis/testing/visibility_scenes.hpp"
#include "nvis/visibility/tree/locate.hpp"
#include "nvis/visibility/visibility.hpp"

using namespace nvis;
using vis_test::box;
using vis_test::Pts;

namespace {

// The box [lo, hi]^(n-1) x {h} with coordinate i (i < n-1) set to [l, r].
template <std::size_t n>
Pts<n> slab_with(double h, double lo, double hi, std::size_t i, double l, double r) {
  std::array<double, n> a{}, b{};
  for (std::size_t k = 0; k + 1 < n; ++k) {
    a[k] = lo;
    b[k] = hi;
  }
  a[i] = l;
  b[i] = r;
  a[n - 1] = b[n - 1] = h;
  return box<n>(a, b);
}

// A witness stabs both faces' interiors, and the exact segment judge gives
// it the label it claims.
template <class K, std::size_t n>
void check_witness(const Segment<n>& w, const VisibilityStructure<K, n>& s, int occluded) {
  CHECK(stabs<Exact, n>(w.a, w.b, s.shaft.A) == Stab::Interior);
  CHECK(stabs<Exact, n>(w.a, w.b, s.shaft.B) == Stab::Interior);
  CHECK(vis_test::judge<Exact, n>(w.a, w.b, s.occluders) == occluded);
}

// A uniform-ish point strictly inside the convex hull of f.
template <std::size_t n>
Point<n> inside(const Pts<n>& f, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.001, 1);
  std::vector<double> w(f.size());
  double t = 0;
  for (auto& x : w) t += (x = u(rng));
  Point<n> p{};
  for (std::size_t i = 0; i < f.size(); ++i)
    for (std::size_t k = 0; k < n; ++k) p[k] += f[i][k] * (w[i] / t);
  p[n - 1] = f.front()[n - 1];  // the faces lie in x_(n-1) = const
  return p;
}

// Random segments from A to B: the judge's label equals the leaf's.
template <class K, std::size_t n>
void leaves_agree_with_judge(const VisibilityStructure<K, n>& s, std::size_t samples, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::size_t checked = 0;
  for (std::size_t i = 0; i < samples; ++i) {
    const Point<n> a = inside<n>(s.a_points, rng), b = inside<n>(s.b_points, rng);
    const int j = vis_test::judge<Exact, n>(a, b, s.occluders);
    const auto l = locate(s, line_vec<K, n>(homogeneous<n>(a), homogeneous<n>(b)));
    if (j < 0 || !l) continue;
    ++checked;
    INFO("sample " << i << " judge " << j);
    REQUIRE(*l != Label::Empty);
    REQUIRE((*l == Label::Occluded) == (j == 1));
  }
  CHECK(checked > samples / 2);
}

template <class K, std::size_t n>
Visibility answer(const Pts<n>& a, const Pts<n>& b, const std::vector<Pts<n>>& occ,
                  std::size_t samples = 40) {
  const auto s = build_visibility<K, n>(a, b, occ);
  const auto r = visibility(s);
  if (r.visible) check_witness<K, n>(*r.visible, s, 0);
  if (r.occluded) check_witness<K, n>(*r.occluded, s, 1);
  CHECK(r.visible.has_value() == (r.visibility != Visibility::None));
  CHECK(r.occluded.has_value() == (r.visibility != Visibility::Full));
  leaves_agree_with_judge<K, n>(s, samples, 17 + n);
  return r.visibility;
}

// 2 * axes slabs at height h tiling [-4, 4]^(n-1) minus the hole, the box
// [0.4, 0.6] along axes 0 .. axes-1 (a tube along the others when
// axes < n - 1): along axis i, the two slabs beyond the hole, with the axes
// before i restricted to the hole's range. They share boundaries. hole()
// is the plug that fills it exactly.
template <std::size_t n>
Pts<n> ring_box(double h, std::size_t axes, std::size_t i, double l, double r) {
  std::array<double, n> a{}, b{};
  for (std::size_t k = 0; k + 1 < n; ++k) {
    a[k] = k < i && k < axes ? 0.4 : -4;
    b[k] = k < i && k < axes ? 0.6 : 4;
  }
  if (i < n - 1) {
    a[i] = l;
    b[i] = r;
  }
  a[n - 1] = b[n - 1] = h;
  return box<n>(a, b);
}

template <std::size_t n>
std::vector<Pts<n>> ring(double h, std::size_t axes) {
  std::vector<Pts<n>> out;
  for (std::size_t i = 0; i < axes; ++i) {
    out.push_back(ring_box<n>(h, axes, i, -4, 0.4));
    out.push_back(ring_box<n>(h, axes, i, 0.6, 4));
  }
  return out;
}

template <std::size_t n>
Pts<n> hole(double h, std::size_t axes) {
  return ring_box<n>(h, axes, n - 1, 0, 0);
}

// A and B: the unit box (n <= 3) or the simplex with legs n - 1 (n >= 4) in
// x_(n-1) = 0 and 1; the shaft is their prism, whose cross-section at every
// height is the same face, and x_0 = 0 bounds it.
template <class K, std::size_t n>
void known_answers() {
  // Catch identifies a section by its name and line: without the tag, the
  // sections of a second instantiation in the same test case would count as
  // already run and be skipped.
  const std::string tag = " (n = " + std::to_string(n) + ", " + K::name + ")";
  INFO("n = " << n << ", kernel " << K::name);
  const Pts<n> A = vis_test::slab_face<n>(0, 1, 0), B = vis_test::slab_face<n>(0, 1, 1);
  // In n = 5 the hole is a tube bounded along two axes: a full ring of 8
  // boxes takes ~45 s to build (the split's adjacency test on cells of many
  // vertices in D = 15), 4 boxes ~1.3 s.
  const std::size_t axes = n == 5 ? 2 : n - 1;
  SECTION("a ring of occluders leaving a hole: partial" + tag) {
    CHECK(answer<K, n>(A, B, ring<n>(0.5, axes)) == Visibility::Partial);
  }
  SECTION("the ring with its hole plugged by a box sharing its boundaries: none" + tag) {
    auto occ = ring<n>(0.5, axes);
    occ.push_back(hole<n>(0.5, axes));
    CHECK(answer<K, n>(A, B, occ) == Visibility::None);
  }
  SECTION("occluders exactly touching the shaft's boundary from outside: full" + tag) {
    // A wall in the shaft's facet x_0 = 0, a slab ending on that facet and
    // (n >= 3) a slab touching the shaft only along x_0 = x_1 = 0.
    std::array<double, n> lo{}, hi{};
    for (std::size_t k = 1; k + 1 < n; ++k) {
      lo[k] = -1;
      hi[k] = 4;
    }
    lo[n - 1] = 0.2;
    hi[n - 1] = 0.8;
    std::vector<Pts<n>> occ{box<n>(lo, hi), slab_with<n>(0.5, -1, 4, 0, -1, 0)};
    if constexpr (n >= 3) {
      std::array<double, n> cl{}, ch{};
      for (std::size_t k = 0; k + 1 < n; ++k) {
        cl[k] = -1;
        ch[k] = k < 2 ? 0 : 4;
      }
      cl[n - 1] = ch[n - 1] = 0.5;
      occ.push_back(box<n>(cl, ch));
    }
    CHECK(answer<K, n>(A, B, occ) == Visibility::Full);
  }
  SECTION("a slab ending on the shaft's facet from inside: partial" + tag) {
    CHECK(answer<K, n>(A, B, {slab_with<n>(0.5, -1, 4, 0, 0, 0.5)}) == Visibility::Partial);
  }
  SECTION("an occluder exactly filling the cross-section: none" + tag) {
    CHECK(answer<K, n>(A, B, {vis_test::slab_face<n>(0, 1, 0.5)}) == Visibility::None);
  }
}

}  // namespace

TEST_CASE("known answers in every n: n = 2, 3 (Filtered, Exact)") {
  known_answers<Filtered, 2>();
  known_answers<Exact, 2>();
  known_answers<Filtered, 3>();
  known_answers<Exact, 3>();
}

TEST_CASE("known answers in every n: n = 4 (Filtered, Exact)") {
  known_answers<Filtered, 4>();
  known_answers<Exact, 4>();
}

TEST_CASE("known answers in every n: n = 5 (Filtered)") {
  known_answers<Filtered, 5>();
}
