#pragma once
// Dyadic grid points: integer numerators over a per-point power of two, in a
// frame of per-axis power-of-two scales. Affine combinations with dyadic
// weights and per-axis scalings are exact on the grid, so a configuration
// built here is exactly as degenerate as it was constructed to be, at any
// magnitude from 2^-1000 to 2^1000 and with the axes at different
// magnitudes; `to_point` says whether the doubles are the grid values.
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "nvis/geometry/point.hpp"

namespace nvis::fuzz {

template <std::size_t n>
struct Frame {
  std::array<int, n> axis_exp{};  // coordinate i is multiplied by 2^axis_exp[i]
};

template <std::size_t n>
struct GridPoint {
  std::array<std::int64_t, n> num{};
  int shift = 0;  // the value is num * 2^(axis_exp - shift)
};

inline constexpr std::int64_t kGridLimit = std::int64_t{1} << 52;

// x * 2^e in double; `exact` is cleared when the result is not x * 2^e.
inline double scaled(std::int64_t x, int e, bool& exact) {
  if (x >= kGridLimit || x <= -kGridLimit) exact = false;
  const double d = std::ldexp(static_cast<double>(x), e);
  if (!std::isfinite(d) || std::ldexp(d, -e) != static_cast<double>(x)) exact = false;
  return d;
}

template <std::size_t n>
Point<n> to_point(const Frame<n>& f, const GridPoint<n>& g, bool& exact) {
  Point<n> p;
  for (std::size_t i = 0; i < n; ++i) p[i] = scaled(g.num[i], f.axis_exp[i] - g.shift, exact);
  return p;
}

// sum w_i p_i / 2^s with sum w_i = 2^s: an affine combination, exact on the
// grid (the numerators are brought to a common shift first). `exact` is
// cleared on int64 overflow.
template <std::size_t n, std::size_t k>
GridPoint<n> affine(const std::array<GridPoint<n>, k>& p, const std::array<std::int64_t, k>& w, int s,
                    bool& exact) {
  int top = 0;
  for (const auto& q : p) top = q.shift > top ? q.shift : top;
  GridPoint<n> out;
  out.shift = top + s;
  for (std::size_t i = 0; i < n; ++i) {
    __int128 acc = 0;
    for (std::size_t j = 0; j < k; ++j) acc += static_cast<__int128>(p[j].num[i]) * w[j] * (__int128{1} << (top - p[j].shift));
    if (acc >= kGridLimit || acc <= -kGridLimit) exact = false;
    out.num[i] = static_cast<std::int64_t>(acc);
  }
  return out;
}

}  // namespace nvis::fuzz
