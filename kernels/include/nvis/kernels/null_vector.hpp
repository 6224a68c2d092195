#pragma once
// A tight interval enclosure of a constructed ray, re-derived from the
// hyperplanes it lies on (support.hpp) instead of from its chain of
// constructions. Along a chain of splits the polytopes shrink, the edges cut
// get short, and each interval combine (h.r1) r2 - (h.r2) r1 cancels: the
// intervals of the vertices twenty splits deep are as wide as their values
// (docs/kernels.md). The D - 1 hyperplanes through a vertex are input-sized
// and far from parallel, so one interval Gaussian elimination on them gives
// the vertex back to a few units in the last place.
//
// Rigour: each plane's enclosure holds a positive multiple l_i f_i of the
// exact hyperplane f_i. The elimination runs on the enclosures with pivots
// whose intervals exclude zero, so it encloses the same elimination on the
// real rows l_i f_i: those D - 1 rows are independent, their null space is
// the ray's line, and the back substitution (free coordinate 1) encloses a
// nonzero multiple m v of the ray v. The witness plane g has g . v > 0, so
// the sign of g . x is the sign of m; when it is not certain, or any pivot
// is, nothing is returned and the caller goes on as without a support.
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>

#include "nvis/kernels/interval.hpp"
#include "nvis/kernels/support.hpp"

namespace nvis {

namespace detail {

// The smallest magnitude in x; 0 when x holds 0 (or is not a number).
inline double mignitude(const Interval& x) {
  if (x.inf() > 0) return x.inf();
  if (x.sup() < 0) return -x.sup();
  return 0;
}

// The column of `row` with the largest certain magnitude among those not
// yet pivots, or D when every such entry may be zero.
template <std::size_t D>
std::size_t pivot_column(const std::array<Interval, D>& row, const std::array<bool, D>& used) {
  std::size_t best = D;
  double m = 0;
  for (std::size_t c = 0; c < D; ++c)
    if (!used[c] && detail::mignitude(row[c]) > m) m = detail::mignitude(row[c]), best = c;
  return best;
}

// A D-1 by D echelon form: row j is zero (and not stored) in the pivot
// columns of the rows before it.
template <std::size_t D>
struct Echelon {
  std::array<std::array<Interval, D>, D - 1> row;
  std::array<std::size_t, D - 1> pivot;
  std::array<bool, D> used{};
  std::size_t rank = 0;

  // Reduce `r` by the rows so far; keep it when some entry is certainly
  // nonzero.
  void add(std::array<Interval, D> r) {
    std::array<bool, D> done{};
    for (std::size_t j = 0; j < rank; ++j) {
      const std::size_t p = pivot[j];
      const Interval f = r[p] / row[j][p];
      done[p] = true;
      for (std::size_t c = 0; c < D; ++c)
        if (!done[c]) r[c] -= f * row[j][c];
    }
    const std::size_t c = pivot_column<D>(r, used);
    if (c == D) return;
    row[rank] = r;
    pivot[rank] = c;
    used[c] = true;
    ++rank;
  }

  // The null vector with the one free coordinate 1 (rank D - 1).
  std::array<Interval, D> null_vector() const {
    std::array<Interval, D> x;
    std::size_t free = 0;
    while (used[free]) ++free;
    x[free] = 1;
    std::array<bool, D> known{};
    known[free] = true;
    for (std::size_t j = rank; j-- > 0;) {
      Interval s = 0;
      for (std::size_t c = 0; c < D; ++c)
        if (known[c]) s += row[j][c] * x[c];
      x[pivot[j]] = -s / row[j][pivot[j]];
      known[pivot[j]] = true;
    }
    return x;
  }
};

}  // namespace detail

// An enclosure of a positive multiple of the ray described by `s`, scaled
// to magnitude about 1, or nothing when the intervals cannot certify it.
template <std::size_t D>
std::optional<std::array<Interval, D>> null_vector(const Support<D>& s) {
  static_assert(D >= 2);
  RoundingGuard guard;
  detail::Echelon<D> e;
  s.for_each_plane([&](const std::array<Interval, D>& p) {
    e.add(p);
    return e.rank + 1 < D;
  });
  if (e.rank + 1 < D) return std::nullopt;
  std::array<Interval, D> x = e.null_vector();
  const auto& w = s.table->planes[s.witness()];
  Interval g = 0;
  for (std::size_t c = 0; c < D; ++c) g += w[c] * x[c];
  if (!(g.inf() > 0) && !(g.sup() < 0)) return std::nullopt;
  if (g.sup() < 0)
    for (auto& v : x) v = -v;
  for (const auto& v : x)
    if (!std::isfinite(v.inf()) || !std::isfinite(v.sup())) return std::nullopt;
  return normalized<D>(x);
}

}  // namespace nvis
