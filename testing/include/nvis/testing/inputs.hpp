#pragma once
// Input generators shared by the tests, the benchmarks and the fuzz harness.
// Every generator is a pure function of an std::mt19937_64, so a printed seed
// reproduces a run. Four classes of input:
//   Random          coordinates uniform in [-1, 1]
//   Degenerate      integer grid points lying exactly on a common hyperplane
//                   (large enough integers that double products round, so a
//                   double determinant is usually not the true zero)
//   NearDegenerate  points on a common hyperplane, each moved by at most
//                   2^-40 (relative), so the determinant is tiny but nonzero
//   Extreme         random points scaled by 10^k, k in [-300, 300], where
//                   double products overflow or underflow
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string_view>
#include <vector>

#include "nvis/geometry/point.hpp"

namespace nvis::gen {

using Rng = std::mt19937_64;

enum class InputClass { Random, Degenerate, NearDegenerate, Extreme };

inline constexpr std::array<InputClass, 4> all_classes{InputClass::Random, InputClass::Degenerate,
                                                       InputClass::NearDegenerate, InputClass::Extreme};

constexpr std::string_view to_string(InputClass c) {
  switch (c) {
    case InputClass::Random:
      return "random";
    case InputClass::Degenerate:
      return "degenerate";
    case InputClass::NearDegenerate:
      return "near";
    case InputClass::Extreme:
      return "extreme";
  }
  return "?";
}

// An unsigned setting from the environment, or `fallback` when unset or
// not a number.
inline std::uint64_t env_u64(const char* name, std::uint64_t fallback) {
  const char* s = std::getenv(name);
  if (s == nullptr || *s == '\0') return fallback;
  char* end = nullptr;
  const unsigned long long v = std::strtoull(s, &end, 10);
  return (end != nullptr && *end == '\0') ? v : fallback;
}

// The seed of a differential test: NVIS_SEED, or `fallback`; printed once
// under the test's name, so that a failure can be replayed.
inline std::uint64_t printed_seed(const char* test, std::uint64_t fallback) {
  const std::uint64_t v = env_u64("NVIS_SEED", fallback);
  std::printf("%s: NVIS_SEED=%llu\n", test, static_cast<unsigned long long>(v));
  return v;
}

// The cases per class of a differential test: NVIS_CHECK_CASES, default 200.
inline std::size_t check_cases() {
  return static_cast<std::size_t>(env_u64("NVIS_CHECK_CASES", 200));
}

inline double uniform(Rng& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

inline std::int64_t uniform_int(Rng& rng, std::int64_t lo, std::int64_t hi) {
  return std::uniform_int_distribution<std::int64_t>(lo, hi)(rng);
}

template <std::size_t n>
Point<n> random_point(Rng& rng, double lo = -1, double hi = 1) {
  Point<n> p;
  for (auto& x : p) x = uniform(rng, lo, hi);
  return p;
}

// A hyperplane of the n-space through `base`, spanned by n-1 directions:
// points base + sum_j c_j d_j. Integer data when `integer`.
template <std::size_t n>
struct Plane {
  Point<n> base;
  std::array<Point<n>, n - 1> dirs;
};

template <std::size_t n>
Plane<n> random_plane(Rng& rng, bool integer) {
  Plane<n> h;
  for (auto& x : h.base)
    x = integer ? static_cast<double>(uniform_int(rng, -(1 << 20), 1 << 20)) : uniform(rng, -1, 1);
  for (auto& d : h.dirs)
    for (auto& x : d)
      x = integer ? static_cast<double>(uniform_int(rng, -(1 << 10), 1 << 10)) : uniform(rng, -1, 1);
  return h;
}

// A point of the plane. With integer data and integer coefficients below
// 2^10 every coordinate is an integer below 2^23, so exact in double.
template <std::size_t n>
Point<n> plane_point(Rng& rng, const Plane<n>& h, bool integer) {
  Point<n> p = h.base;
  for (const auto& d : h.dirs) {
    const double c =
        integer ? static_cast<double>(uniform_int(rng, -(1 << 10), 1 << 10)) : uniform(rng, -1, 1);
    for (std::size_t i = 0; i < n; ++i) p[i] += c * d[i];
  }
  return p;
}

// Move each coordinate by a relative amount of at most eps.
template <std::size_t n>
Point<n> nudge(Rng& rng, Point<n> p, double eps = 0x1p-40) {
  for (auto& x : p) x += uniform(rng, -eps, eps) * std::fmax(1.0, std::fabs(x));
  return p;
}

// n random points of [-1, 1]^n: a simplex face, up to degeneracy.
template <std::size_t n>
std::vector<Point<n>> random_simplex(Rng& rng) {
  std::vector<Point<n>> out;
  for (std::size_t i = 0; i < n; ++i) out.push_back(random_point<n>(rng));
  return out;
}

// sum w_i p_i with random weights summing to 1 (affine when `affine`, so
// some may be negative; convex otherwise).
template <std::size_t n>
Point<n> combination(Rng& rng, const std::vector<Point<n>>& pts, bool affine) {
  std::vector<double> w(pts.size());
  double s = 0;
  for (auto& x : w) s += (x = affine ? uniform(rng, -1, 2) : uniform(rng, 0, 1));
  Point<n> out{};
  for (std::size_t j = 0; j < pts.size(); ++j)
    for (std::size_t i = 0; i < n; ++i) out[i] += w[j] / s * pts[j][i];
  return out;
}

template <std::size_t n>
Point<n> scaled(Point<n> p, double s) {
  for (auto& x : p) x *= s;
  return p;
}

inline double extreme_scale(Rng& rng) {
  return std::pow(10.0, static_cast<double>(uniform_int(rng, -300, 300)));
}

// n+1 points of the n-space of the given class: the rows of the determinant
// behind orientation and side.
template <std::size_t n>
std::array<Point<n>, n + 1> points(Rng& rng, InputClass c) {
  std::array<Point<n>, n + 1> out;
  if (c == InputClass::Random) {
    for (auto& p : out) p = random_point<n>(rng);
  } else if (c == InputClass::Extreme) {
    // One scale for all, or one per point: both overflow double products.
    const bool common = uniform_int(rng, 0, 1) == 0;
    const double s = extreme_scale(rng);
    for (auto& p : out) p = scaled<n>(random_point<n>(rng), common ? s : extreme_scale(rng));
  } else {
    const bool exact = c == InputClass::Degenerate;
    const Plane<n> h = random_plane<n>(rng, exact);
    for (auto& p : out)
      p = exact ? plane_point<n>(rng, h, true) : nudge<n>(rng, plane_point<n>(rng, h, false));
  }
  return out;
}

template <std::size_t n>
std::array<HPoint<n>, n + 1> rows(Rng& rng, InputClass c) {
  const auto pts = points<n>(rng, c);
  std::array<HPoint<n>, n + 1> out;
  for (std::size_t i = 0; i <= n; ++i) out[i] = homogeneous<n>(pts[i]);
  return out;
}

// A simplex face (n points spanning a hyperplane) and a line PQ.
template <std::size_t n>
struct StabCase {
  std::vector<Point<n>> face;
  Point<n> p, q;
};

// For Degenerate, the line passes exactly through a point of the face's
// boundary facet spanned by its first n-1 vertices (all coordinates are
// integers, exact in double); for NearDegenerate that point is nudged by
// 2^-40. Random and Extreme faces and lines are independent random points.
template <std::size_t n>
StabCase<n> stab_case(Rng& rng, InputClass c) {
  StabCase<n> s;
  if (c == InputClass::Random || c == InputClass::Extreme) {
    const double k = c == InputClass::Extreme ? extreme_scale(rng) : 1.0;
    for (std::size_t i = 0; i < n; ++i) s.face.push_back(scaled<n>(random_point<n>(rng), k));
    s.p = scaled<n>(random_point<n>(rng), k);
    s.q = scaled<n>(random_point<n>(rng), k);
    return s;
  }
  // Vertices are multiples of 2^10 so that a combination with weights
  // w_j / 2^10 is an integer point.
  constexpr std::int64_t unit = 1 << 10;
  for (std::size_t i = 0; i < n; ++i) {
    Point<n> v;
    for (auto& x : v) x = static_cast<double>(unit * uniform_int(rng, -(1 << 12), 1 << 12));
    s.face.push_back(v);
  }
  Point<n> m = s.face[0];
  std::int64_t left = unit;
  for (std::size_t j = 1; j + 1 < n; ++j) {
    const std::int64_t w = uniform_int(rng, 0, left);
    left -= w;
    for (std::size_t i = 0; i < n; ++i) m[i] += static_cast<double>(w) * (s.face[j][i] - s.face[0][i]) / unit;
  }
  s.p = c == InputClass::Degenerate ? m : nudge<n>(rng, m);
  for (auto& x : s.q) x = static_cast<double>(uniform_int(rng, -(1 << 22), 1 << 22));
  return s;
}

// The kernel vector of K holding exactly the doubles x.
template <class K, std::size_t D>
typename K::template Vec<D> kernel_vec(const std::array<double, D>& x) {
  return K::template make_vec<D>([x](auto tag) {
    using T = typename decltype(tag)::type;
    std::array<T, D> out;
    for (std::size_t i = 0; i < D; ++i) out[i] = T(x[i]);
    return out;
  });
}

}  // namespace nvis::gen
