#pragma once
// A pool of points for one case, built to break geometry code: small integer
// grids (many exact coincidences), affine combinations of pool points
// (collinear, coplanar, in a common flat: exactly degenerate), duplicates,
// nudges of 2^-1 .. 2^-60 grid units (near-degenerate), large translations
// (cancellation), and per-axis magnitudes from 2^-1000 to 2^960, equal or
// mixed within one input.
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "nvis_fuzz/grid.hpp"
#include "nvis_fuzz/source.hpp"

namespace nvis::fuzz {

template <std::size_t n>
struct Pool {
  Frame<n> frame;
  std::vector<GridPoint<n>> grid;
  std::vector<Point<n>> pts;  // the doubles; pts[i] is grid[i] when `exact`
  bool exact = true;
};

template <std::size_t n>
Frame<n> random_frame(Source& src) {
  Frame<n> f;
  const auto mode = src.below(5);
  const int common = static_cast<int>(src.between(-1000, 960));
  for (auto& e : f.axis_exp) {
    if (mode == 0) e = 0;
    if (mode == 1) e = common;
    if (mode == 2) e = static_cast<int>(src.between(-1000, 960));
    if (mode == 3) e = static_cast<int>(src.between(-60, 60));
    if (mode == 4) e = src.chance(2) ? -1000 + static_cast<int>(src.below(40)) : 930 + static_cast<int>(src.below(40));
  }
  return f;
}

inline std::int64_t random_int(Source& src, int bits) {
  const std::int64_t m = std::int64_t{1} << bits;
  return src.between(-m, m);
}

template <std::size_t n>
GridPoint<n> random_grid_point(Source& src, int bits) {
  GridPoint<n> g;
  for (auto& x : g.num) x = random_int(src, bits);
  return g;
}

// An affine combination of k pool points with small weights summing to 2^s.
template <std::size_t n, std::size_t k>
GridPoint<n> random_affine(Source& src, const std::vector<GridPoint<n>>& grid, bool& exact) {
  std::array<GridPoint<n>, k> p;
  std::array<std::int64_t, k> w;
  const int s = static_cast<int>(src.below(4));
  std::int64_t sum = 0;
  for (std::size_t j = 0; j < k; ++j) {
    p[j] = grid[src.below(grid.size())];
    w[j] = j + 1 < k ? src.between(-4, 4) : (std::int64_t{1} << s) - sum;
    sum += w[j];
  }
  return affine<n, k>(p, w, s, exact);
}

template <std::size_t n>
GridPoint<n> random_affine_any(Source& src, const std::vector<GridPoint<n>>& grid, bool& exact) {
  switch (src.below(n - 1)) {
    case 0: return random_affine<n, 2>(src, grid, exact);
    case 1: return random_affine<n, 3>(src, grid, exact);
    case 2: return random_affine<n, 4>(src, grid, exact);
    default: return random_affine<n, 5>(src, grid, exact);
  }
}

// One coordinate moved by c 2^-k grid units, k in 1..60 (exact on the grid
// while the numerator fits).
template <std::size_t n>
GridPoint<n> nudged(Source& src, GridPoint<n> g, bool& exact) {
  const int k = 1 + static_cast<int>(src.below(60));
  const std::int64_t c = src.chance(2) ? 1 : src.between(-3, 3);
  const int room = g.shift < 60 ? 60 - g.shift : 0;
  const int kk = k < room ? k : room;
  for (auto& x : g.num) {
    const __int128 v = static_cast<__int128>(x) * (__int128{1} << kk);
    if (v >= kGridLimit || v <= -kGridLimit) exact = false;
    x = static_cast<std::int64_t>(v);
  }
  // In 128 bits: a numerator that left the grid above (exact = false) may
  // sit at the int64 limit, where adding c overflowed (UBSan, nvis-fuzz
  // n = 2 scenes of test_visibility_oracle); the wrap is the one the
  // scaling's conversion makes.
  std::int64_t& x = g.num[src.below(n)];
  x = static_cast<std::int64_t>(static_cast<__int128>(x) + c);
  g.shift += kk;
  return g;
}

template <std::size_t n>
Pool<n> random_pool(Source& src) {
  Pool<n> pool;
  pool.frame = random_frame<n>(src);
  static constexpr int kBits[] = {1, 1, 2, 3, 5, 8, 13, 20, 30, 45};
  const int bits = kBits[src.below(10)];
  const std::size_t base = 1 + src.below(n + 2);
  for (std::size_t i = 0; i < base; ++i) pool.grid.push_back(random_grid_point<n>(src, bits));
  if (src.chance(4)) {  // a far translation: small differences of big numbers
    const auto offset = random_grid_point<n>(src, 50 - bits);
    for (auto& g : pool.grid)
      for (std::size_t i = 0; i < n; ++i) g.num[i] += offset.num[i];
  }
  const std::size_t derived = src.below(2 * n + 4);
  for (std::size_t i = 0; i < derived; ++i) {
    const auto& any = pool.grid[src.below(pool.grid.size())];
    switch (src.below(5)) {
      case 0: pool.grid.push_back(any); break;
      case 1: pool.grid.push_back(nudged<n>(src, any, pool.exact)); break;
      case 2: pool.grid.push_back(random_grid_point<n>(src, bits)); break;
      default: pool.grid.push_back(random_affine_any<n>(src, pool.grid, pool.exact));
    }
  }
  for (const auto& g : pool.grid) pool.pts.push_back(to_point<n>(pool.frame, g, pool.exact));
  return pool;
}

// A homogeneous row: a pool point, or now and then a basis direction or the
// origin (what the face code feeds the predicates as its off-plane point).
template <std::size_t n>
HPoint<n> random_row(Source& src, const Pool<n>& pool) {
  if (src.chance(12)) return basis_point<n>(src.below(n + 1));
  return homogeneous<n>(pool.pts[src.below(pool.pts.size())]);
}

}  // namespace nvis::fuzz
