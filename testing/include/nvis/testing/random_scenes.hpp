#pragma once
// Random visibility scenes of testing/'s generators, shared by the oracle
// test (tests/test_visibility_oracle.cpp) and the fuzz driver: slab faces
// (visibility_scenes.hpp) with slabs, walls and boxes between them, and
// random simplices (inputs.hpp) with occluders spanned by points between
// them. Every face spans a hyperplane (slabs by construction, simplices
// with probability one), so a refusal of one of these scenes is a bug.
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <random>
#include <vector>

#include "nvis/testing/inputs.hpp"
#include "nvis/testing/visibility_scenes.hpp"

namespace nvis::gen {

template <std::size_t n>
struct PointScene {
  std::vector<Point<n>> a, b;
  std::vector<std::vector<Point<n>>> occ;
};

inline double dyadic(std::mt19937_64& rng, int lo, int hi, int bits) {
  return std::ldexp(static_cast<double>(uniform_int(rng, lo, hi)), -bits);
}

// A slab (parallel to A and B), a wall (a box with one fixed coordinate
// other than the last) or a small box face, at dyadic positions between
// the faces, sometimes reaching past the shaft. Slabs only for n >= 4,
// whose boxes have 2^(n-1) corners.
template <std::size_t n>
std::vector<Point<n>> slab_occluder(std::mt19937_64& rng) {
  const double lo = dyadic(rng, -8, 8, 3), hi = lo + dyadic(rng, 1, 16, 3), h = dyadic(rng, 1, 15, 4);
  switch (n <= 3 ? uniform_int(rng, 0, 2) : 0) {
    case 0:
      return vis_test::shifted<n>(vis_test::slab_face<n>(lo, hi, h), 0, dyadic(rng, -4, 4, 2));
    case 1: {
      std::array<double, n> a, b;
      for (std::size_t i = 0; i < n; ++i) a[i] = lo, b[i] = hi;
      a[n - 1] = dyadic(rng, 1, 7, 3), b[n - 1] = a[n - 1] + dyadic(rng, 1, 8, 4);
      a[0] = b[0] = dyadic(rng, 0, 8, 3);
      return vis_test::box<n>(a, b);
    }
    default: {
      std::array<double, n> a, b;
      for (std::size_t i = 0; i + 1 < n; ++i)
        a[i] = dyadic(rng, -2, 8, 3), b[i] = a[i] + dyadic(rng, 1, 8, 3);
      a[n - 1] = b[n - 1] = h;
      return vis_test::box<n>(a, b);
    }
  }
}

template <std::size_t n>
PointScene<n> slab_scene(std::mt19937_64& rng) {
  PointScene<n> s{vis_test::slab_face<n>(0, 1, 0), vis_test::slab_face<n>(0, 1, 1), {}};
  const auto m = uniform_int(rng, 1, n <= 3 ? 3 : 2);
  for (std::int64_t i = 0; i < m; ++i) s.occ.push_back(slab_occluder<n>(rng));
  return s;
}

// Random simplices A and B = A's draw moved up by 2 (inputs.hpp), and
// occluders spanned by convex combinations of their points.
template <std::size_t n>
PointScene<n> simplex_scene(std::mt19937_64& rng) {
  PointScene<n> s{random_simplex<n>(rng), random_simplex<n>(rng), {}};
  for (auto& p : s.b) p[n - 1] += 2;
  std::vector<Point<n>> both = s.a;
  both.insert(both.end(), s.b.begin(), s.b.end());
  const auto m = uniform_int(rng, 1, n <= 3 ? 3 : 1);
  for (std::int64_t i = 0; i < m; ++i) {
    std::vector<Point<n>> o;
    for (std::size_t k = 0; k < n; ++k) o.push_back(combination<n>(rng, both, false));
    s.occ.push_back(o);
  }
  return s;
}

}  // namespace nvis::gen
