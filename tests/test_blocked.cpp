// The n-space test of the occluded label (blocked.hpp): an occluder blocks
// lines of positive measure iff its hyperplane is neither H_A nor H_B and it
// meets int conv(A u B) in a set open in its hyperplane. Hand-built cases
// in every n, on Filtered and Exact, and for n = 2, 3 against the
// from-scratch query's answer and the tree's (full exactly when nothing is
// blocked).
#include <catch2/catch.hpp>

#include "nvis/instances.hpp"
#include "nvis/kernels/kernels.hpp"
#include "nvis/testing/visibility_scenes.hpp"
#include "nvis/visibility/visibility.hpp"

using namespace nvis;
using vis_test::box;
using vis_test::Pts;

namespace {

// [0, 1]^(n-1) x [h0, h1] with coordinate 0 in [x0, x1].
template <std::size_t n>
Pts<n> slab(double x0, double x1, double h0, double h1) {
  std::array<double, n> lo{}, hi{};
  for (std::size_t k = 0; k + 1 < n; ++k) hi[k] = 1;
  lo[0] = x0;
  hi[0] = x1;
  lo[n - 1] = h0;
  hi[n - 1] = h1;
  return box<n>(lo, hi);
}

template <class K, std::size_t n>
void expect(const Pts<n>& occluder, bool blocks) {
  const Pts<n> a = slab<n>(0, 1, 0, 0), b = slab<n>(0, 1, 1, 1);
  const auto s = visibility_input<K, n>(a, b, {occluder});
  CHECK(blocks_positive_measure<K, n>(s.shaft, s.occluders[0]) == blocks);
  CHECK(occluded_has_measure<K, n>(s) == blocks);
  // The queries only where box faces keep the line space small (at n = 5
  // these scenes took minutes).
  if constexpr (n <= 3) {
    CHECK((visibility<K, n>(a, b, {occluder}).visibility != Visibility::Full) == blocks);
    CHECK((visibility(build_visibility<K, n>(a, b, {occluder})).visibility != Visibility::Full) == blocks);
  }
}

template <class K, std::size_t n>
void known_cases() {
  INFO("n = " << n << ", kernel " << K::name);
  // A small square between the faces: partial.
  expect<K, n>(slab<n>(0.4, 0.6, 0.5, 0.5), true);
  // Far outside the shaft, and touching its side x_0 = 1 from outside.
  expect<K, n>(slab<n>(5, 6, 0.5, 0.5), false);
  expect<K, n>(slab<n>(1, 1.2, 0.5, 0.5), false);
  // Reaching inside the shaft by a tenth.
  expect<K, n>(slab<n>(0.9, 1.1, 0.5, 0.5), true);
  // In H_A over A, in H_B over B: every segment meets it at an end only.
  expect<K, n>(slab<n>(0.2, 0.8, 0, 0), false);
  expect<K, n>(slab<n>(0.2, 0.8, 1, 1), false);
  // Standing across the shaft in x_0 = 1/2, and in the side x_0 = 1.
  expect<K, n>(slab<n>(0.5, 0.5, 0.2, 0.8), true);
  expect<K, n>(slab<n>(1, 1, 0.2, 0.8), false);
}

// n = 5 on the prism between two 4-simplices (box faces of 16 vertices
// made the shaft alone take minutes).
void simplex_cases() {
  const auto simplex = [](double h) {
    Pts<5> f{{0, 0, 0, 0, h}};
    for (std::size_t i = 0; i < 4; ++i) {
      Point<5> p{0, 0, 0, 0, h};
      p[i] = 1;
      f.push_back(p);
    }
    return f;
  };
  const auto blocks = [&](std::array<double, 5> lo, std::array<double, 5> hi) {
    const auto s = visibility_input<Filtered, 5>(simplex(0), simplex(1), {box<5>(lo, hi)});
    return blocks_positive_measure<Filtered, 5>(s.shaft, s.occluders[0]);
  };
  CHECK(blocks({0.1, 0.1, 0.1, 0.1, 0.5}, {0.2, 0.2, 0.2, 0.2, 0.5}));
  CHECK_FALSE(blocks({5, 0.1, 0.1, 0.1, 0.5}, {6, 0.2, 0.2, 0.2, 0.5}));
  CHECK_FALSE(blocks({-0.2, 0.1, 0.1, 0.1, 0.5}, {0, 0.2, 0.2, 0.2, 0.5}));
  CHECK_FALSE(blocks({0.1, 0.1, 0.1, 0.1, 0}, {0.2, 0.2, 0.2, 0.2, 0}));
  CHECK(blocks({0.1, 0, 0, 0, 0.2}, {0.1, 0.2, 0.2, 0.2, 0.8}));
}

}  // namespace

TEST_CASE("an occluder blocks lines of positive measure iff it meets the shaft's interior (n = 2 and 3)") {
  known_cases<Filtered, 2>();
  known_cases<Exact, 2>();
  known_cases<Filtered, 3>();
  known_cases<Exact, 3>();
}

TEST_CASE("an occluder blocks lines of positive measure iff it meets the shaft's interior (n = 4 and 5)") {
  known_cases<Filtered, 4>();
  simplex_cases();
}
