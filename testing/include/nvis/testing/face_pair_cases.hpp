#pragma once
// Pairs of faces in a chosen configuration, with small-integer coordinates
// (every construction exact in double), for test_face_pair and
// test_minimal_polytope. Face A lies in z = 0 and face B in z = y1 - c
// (coordinates (y1..y(n-1), z)), so H_A ^ H_B is the (n-2)-flat
// {z = 0, y1 = c}; the range of y1 over each face's vertices decides the
// configuration. An integer affine map then moves the pair off the axes.
#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <optional>
#include <random>
#include <vector>

#include "nvis/geometry/face.hpp"
#include "nvis/kernels/error.hpp"

namespace nvis::testing {

enum class Kind { Regular, BoundaryB, BoundaryBoth, InteriorA, InteriorBoth };
inline constexpr std::array<Kind, 5> all_kinds{Kind::Regular, Kind::BoundaryB, Kind::BoundaryBoth,
                                               Kind::InteriorA, Kind::InteriorBoth};

template <std::size_t n>
struct PairCase {
  std::vector<Point<n>> a, b;
};

inline int rand_int(std::mt19937_64& rng, int lo, int hi) {
  return std::uniform_int_distribution<int>(lo, hi)(rng);
}

// y1 ranges of A's and B's vertices for a kind (c = 0); `touch` forces the
// first vertex to the end y1 = 0.
struct Ranges {
  int a_lo, a_hi, b_lo, b_hi;
  bool a_touch, b_touch;
};

inline Ranges ranges(Kind k) {
  switch (k) {
    case Kind::Regular:
      return {-6, -1, 1, 6, false, false};
    case Kind::BoundaryB:
      return {-6, -1, 0, 6, false, true};
    case Kind::BoundaryBoth:
      return {-6, 0, 0, 6, true, true};
    case Kind::InteriorA:
      return {-4, 4, 0, 6, false, false};
    case Kind::InteriorBoth:
      return {-4, 4, -4, 4, false, false};
  }
  return {};
}

template <std::size_t n>
Point<n> affine(const std::array<std::array<int, n>, n>& m, const Point<n>& t, const Point<n>& p) {
  Point<n> r = t;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) r[i] += m[i][j] * p[j];
  return r;
}

// `extra` points beyond the n of a simplex make faces with more vertices.
template <std::size_t n>
PairCase<n> make_case(std::mt19937_64& rng, Kind kind, std::size_t extra) {
  const Ranges r = ranges(kind);
  PairCase<n> pc;
  for (int face = 0; face < 2; ++face) {
    auto& pts = face == 0 ? pc.a : pc.b;
    for (std::size_t v = 0; v < n + extra; ++v) {
      Point<n> p{};
      const bool touch = v == 0 && (face == 0 ? r.a_touch : r.b_touch);
      p[0] = touch ? 0 : rand_int(rng, face == 0 ? r.a_lo : r.b_lo, face == 0 ? r.a_hi : r.b_hi);
      for (std::size_t i = 1; i + 1 < n; ++i) p[i] = rand_int(rng, -4, 4);
      p[n - 1] = face == 0 ? 0 : p[0];
      pts.push_back(p);
    }
  }
  // In n = 2 the first coordinate is y1 itself; interior kinds need a vertex
  // strictly on each side.
  if (kind == Kind::InteriorA || kind == Kind::InteriorBoth) {
    pc.a[0][0] = -3, pc.a[1][0] = 3;
    if (kind == Kind::InteriorBoth) pc.b[0][0] = pc.b[0][n - 1] = -2, pc.b[1][0] = pc.b[1][n - 1] = 2;
  }
  std::array<std::array<int, n>, n> m{};
  for (std::size_t i = 0; i < n; ++i) m[i][i] = 1;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j)
      m[i][j] = rand_int(rng, -1, 1);  // unit upper triangular: invertible
  for (std::size_t i = 0; i < n; ++i) std::swap(m[i], m[(i + 1) % n]);
  Point<n> t;
  for (auto& x : t) x = rand_int(rng, -3, 3);
  for (auto& p : pc.a) p = affine<n>(m, t, p);
  for (auto& p : pc.b) p = affine<n>(m, t, p);
  return pc;
}

// A valid case (both faces span hyperplanes), retrying degenerate draws.
template <class K, std::size_t n>
std::pair<Face<n>, Face<n>> make_faces(std::mt19937_64& rng, Kind kind, std::size_t extra) {
  for (;;) {
    const auto pc = make_case<n>(rng, kind, extra);
    try {
      return {make_face<K, n>(pc.a), make_face<K, n>(pc.b)};
    } catch (const Error&) {
    }
  }
}

// A point of the face: a convex combination of its vertices with weights
// w_i / 16 (exact in double), through vertices and edges when few weights
// are nonzero.
template <std::size_t n>
Point<n> face_point(std::mt19937_64& rng, const Face<n>& f) {
  const std::size_t m = f.vertices.size();
  std::vector<int> w(m, 0);
  const std::size_t support = static_cast<std::size_t>(rand_int(rng, 1, static_cast<int>(m)));
  for (int unit = 0; unit < 16; ++unit)
    w[static_cast<std::size_t>(rand_int(rng, 0, static_cast<int>(support) - 1))]++;
  std::shuffle(w.begin(), w.end(), rng);
  Point<n> p{};
  for (std::size_t i = 0; i < m; ++i)
    for (std::size_t k = 0; k < n; ++k) p[k] += w[i] * f.vertices[i][k] / 16.0;
  return p;
}

inline std::uint64_t iterations(std::uint64_t fallback) {
  const char* s = std::getenv("NVIS_TEST_ITERATIONS");
  return s != nullptr && *s != '\0' ? std::strtoull(s, nullptr, 10) : fallback;
}

}  // namespace nvis::testing
