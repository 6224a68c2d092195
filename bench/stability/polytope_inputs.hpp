#pragma once
// Inputs of the polytope benchmarks (bench_polytope, bit_growth, the
// stability sweep): pairs of faces in the hyperplanes x_n = 0 and x_n = 1,
// and chains of splits by hyperplanes dual to (n-2)-flats that really cut.
//
// A chain is made once with Filtered (exact decisions) and recorded as the
// flats' input points plus the side followed at each step; every kernel then
// replays the same flats on its own polytopes, so all kernels (and PPL/cdd)
// split the same polytopes as far as their signs agree.
#include <array>
#include <cmath>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "nvis/geometry/face.hpp"
#include "nvis/geometry/line_space.hpp"
#include "nvis/kernels/kernels.hpp"
#include "nvis/polytope/minimal_polytope.hpp"
#include "nvis/polytope/split.hpp"
#include "nvis/testing/inputs.hpp"

namespace nvis::bench {

enum class Shape { Standard, Random, Quad, Octagon };

inline std::string to_string(Shape s) {
  switch (s) {
    case Shape::Standard:
      return "standard";
    case Shape::Random:
      return "random";
    case Shape::Quad:
      return "quad";
    case Shape::Octagon:
      return "octagon";
  }
  return "?";
}

template <std::size_t n>
Point<n> lifted(const std::array<double, n - 1>& xy, double h) {
  Point<n> p;
  for (std::size_t i = 0; i + 1 < n; ++i) p[i] = xy[i];
  p[n - 1] = h;
  return p;
}

// A face at x_n = h: the standard simplex conv(0, e_1..e_(n-1)), a random
// simplex in [0,1]^(n-1), or (n = 3) a regular k-gon of radius 1/2 turned by
// `turn` so that the two faces' edges are not parallel.
template <std::size_t n>
std::vector<Point<n>> face_points(Shape s, double h, gen::Rng& rng, double turn) {
  std::vector<Point<n>> out;
  if (s == Shape::Standard || s == Shape::Random) {
    for (std::size_t i = 0; i < n; ++i) {
      std::array<double, n - 1> xy{};
      if (s == Shape::Random)
        for (auto& x : xy) x = gen::uniform(rng, 0, 1);
      else if (i > 0)
        xy[i - 1] = 1;
      out.push_back(lifted<n>(xy, h));
    }
    return out;
  }
  if constexpr (n == 3) {
    const int k = s == Shape::Quad ? 4 : 8;
    for (int i = 0; i < k; ++i) {
      const double a = turn + 2 * M_PI * i / k;
      out.push_back(lifted<3>({0.5 + 0.5 * std::cos(a), 0.5 + 0.5 * std::sin(a)}, h));
    }
  }
  return out;
}

template <std::size_t n>
struct FacePoints {
  std::vector<Point<n>> a, b;
};

template <std::size_t n>
FacePoints<n> face_pair(Shape s, std::uint64_t seed) {
  gen::Rng rng(seed);
  FacePoints<n> f;
  f.a = face_points<n>(s, 0, rng, 0);
  f.b = face_points<n>(s, 1, rng, 0.3);
  return f;
}

// The minimal polytope of a regular pair (one cone).
template <class K, std::size_t n>
LineCone<K, n> minimal_cone(const FacePoints<n>& f) {
  const auto mp = minimal_polytope<K, n>(make_face<K, n>(f.a), make_face<K, n>(f.b));
  return mp.polytopes().front();
}

// One split of a recorded chain: the flat's points and the side followed
// (+1 positive part, -1 negative part; the other one when it is empty).
template <std::size_t n>
struct ChainStep {
  std::array<HPoint<n>, n - 1> flat;
  int side = 1;
};

template <std::size_t n>
using ChainSpec = std::vector<ChainStep<n>>;

// h_F . m for the flat through pts, without the kernels' rescaling, so that
// it is linear in each point.
template <std::size_t n>
double raw_side(const std::array<HPoint<n>, n - 1>& pts, const std::array<double, line_space_dim<n>>& m) {
  const auto h = hyperplane_of_flat<n + 1, double>(wedge_points<double, n + 1, n - 1>(pts));
  double s = 0;
  for (std::size_t i = 0; i < h.size(); ++i) s += h[i] * m[i];
  return s;
}

// A flat whose dual hyperplane passes (up to rounding) through the bivector
// m: n-2 random points of the region between the faces, and the last point
// on the affine hyperplane {x : h_F(x) . m = 0}, which is linear in x; then
// that point is moved by a relative amount `nudge` (0 for none).
template <std::size_t n>
std::array<HPoint<n>, n - 1> flat_through(gen::Rng& rng, const std::array<double, line_space_dim<n>>& m,
                                          double nudge) {
  std::array<HPoint<n>, n - 1> pts;
  for (std::size_t i = 0; i + 2 < n; ++i) pts[i] = homogeneous<n>(gen::random_point<n>(rng, -0.5, 1.5));
  std::array<double, n + 1> c;
  for (std::size_t k = 0; k <= n; ++k) {
    pts[n - 2] = basis_point<n>(k);
    c[k] = raw_side<n>(pts, m);
  }
  Point<n> y = gen::random_point<n>(rng, -0.5, 1.5);
  double cy = c[n], cc = 0;
  for (std::size_t i = 0; i < n; ++i) cy += c[i] * y[i], cc += c[i] * c[i];
  if (cc > 0)
    for (std::size_t i = 0; i < n; ++i) y[i] -= cy / cc * c[i];
  if (nudge > 0)
    for (auto& x : y) x += gen::uniform(rng, -nudge, nudge) * std::fmax(1.0, std::fabs(x));
  pts[n - 2] = homogeneous<n>(y);
  return pts;
}

template <std::size_t D>
std::array<double, D> unit_scaled(std::array<double, D> v) {
  double m = 0;
  for (double x : v) m = std::fmax(m, std::fabs(x));
  if (m > 0)
    for (double& x : v) x /= m;
  return v;
}

// A random interior point of the cone (positive weights on its vertices),
// or, with `toward_vertex` in (0,1), a point within about that fraction of
// the cone's size from a random vertex.
template <std::size_t n>
std::array<double, line_space_dim<n>> target_bivector(gen::Rng& rng, const LineCone<Filtered, n>& c,
                                                      double toward_vertex) {
  constexpr std::size_t D = line_space_dim<n>;
  std::array<double, D> m{};
  for (const auto& v : c.vertices()) {
    const auto a = unit_scaled<D>(Filtered::approx<D>(v));
    const double w = gen::uniform(rng, 0.1, 1.0) / static_cast<double>(c.num_vertices());
    for (std::size_t i = 0; i < D; ++i) m[i] += w * a[i];
  }
  if (toward_vertex <= 0) return m;
  const auto idx =
      static_cast<std::size_t>(gen::uniform_int(rng, 0, static_cast<std::int64_t>(c.num_vertices()) - 1));
  const auto v = unit_scaled<D>(Filtered::approx<D>(c.vertex(idx)));
  const auto mu = unit_scaled<D>(m);
  for (std::size_t i = 0; i < D; ++i) m[i] = v[i] + toward_vertex * (mu[i] - v[i]);
  return m;
}

// The part a chain follows: the recorded side, or the other when that one is
// empty; nullopt when both are.
template <std::size_t D, class K>
std::optional<Cone<D, K>> follow(SplitResult<D, K>&& r, int side) {
  auto& first = side > 0 ? r.positive : r.negative;
  auto& second = side > 0 ? r.negative : r.positive;
  return first ? std::move(first) : std::move(second);
}

// The cap on the vertices of a chain's polytopes (NVIS_MAX_VERTICES,
// default 1000): a 2-neighborly polytope split into p and N-p vertices gets
// p(N-p) new ones, so unchecked chains in n >= 4 reach many thousands.
inline std::size_t max_vertices() {
  return gen::env_u64("NVIS_MAX_VERTICES", 1000);
}

// A random side, or the other one when that part exists and the chosen one
// exceeds the vertex cap.
template <std::size_t D, class K>
int pick_side(gen::Rng& rng, const SplitResult<D, K>& r) {
  const int side = gen::uniform_int(rng, 0, 1) ? 1 : -1;
  const auto& chosen = side > 0 ? r.positive : r.negative;
  const auto& other = side > 0 ? r.negative : r.positive;
  if (chosen && other && chosen->num_vertices() > max_vertices() &&
      other->num_vertices() < chosen->num_vertices())
    return -side;
  return side;
}

// A chain of `length` splits of `start`, each through a random interior
// point (toward_vertex = 0) or close to a vertex; the side is random. With
// `strict_cap` the followed part never exceeds the vertex cap: a split whose
// both parts do is drawn again (up to 16 times), and the chain ends when
// none keeps under it (each split of a 2-neighborly polytope can double the
// larger part, so in n = 4, 5 a loose cap lets chains reach thousands).
template <std::size_t n>
ChainSpec<n> make_chain(const LineCone<Filtered, n>& start, std::size_t length, std::uint64_t seed,
                        double toward_vertex = 0, double nudge = 0, bool strict_cap = false) {
  gen::Rng rng(seed);
  ChainSpec<n> spec;
  LineCone<Filtered, n> cur = start;
  for (std::size_t i = 0; i < length; ++i) {
    std::optional<LineCone<Filtered, n>> next;
    ChainStep<n> s{};
    for (int attempt = 0; attempt < (strict_cap ? 16 : 1); ++attempt) {
      s = {flat_through<n>(rng, target_bivector<n>(rng, cur, toward_vertex), nudge), 1};
      auto parts = split(cur, flat_vec<Filtered, n>(s.flat, 1));
      s.side = pick_side(rng, parts);
      next = follow(std::move(parts), s.side);
      if (!strict_cap || !next || next->num_vertices() <= max_vertices()) break;
      next.reset();
    }
    if (strict_cap && !next) break;
    spec.push_back(s);
    if (!next) break;
    cur = std::move(*next);
  }
  return spec;
}

}  // namespace nvis::bench
