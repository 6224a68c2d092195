#pragma once
// Point sets for make_face, on the grid so that their degeneracies are
// exact: n points spanning a hyperplane plus affine combinations of them
// (points on edges, inside, outside, duplicates: all exactly in the plane),
// and the broken variants each rule of make_face must reject: everything in
// an (n-2)-flat, one point nudged off the plane by 2^-1 .. 2^-60, too few
// distinct points, a NaN or an infinity.
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include "nvis_fuzz/gen_points.hpp"

namespace nvis::fuzz {

template <std::size_t n>
struct FaceInput {
  std::vector<GridPoint<n>> grid;
  std::vector<Point<n>> pts;
  bool exact = true;  // pts are the grid values
};

enum class FaceKind { Regular, Degenerate, NotPlanar, TooFew, NonFinite, Loose };

// The basis points, then `extra` combinations of them (or pool points for a
// loose face), then the kind's defect.
template <std::size_t n>
FaceInput<n> face_from_basis(Source& src, const Pool<n>& pool, const std::vector<GridPoint<n>>& basis, FaceKind kind,
                             std::size_t max_extra = 4) {
  FaceInput<n> in;
  in.exact = pool.exact;
  in.grid = basis;
  const std::size_t extra = src.below(max_extra + 1);
  for (std::size_t i = 0; i < extra; ++i) {
    if (kind == FaceKind::Loose)
      in.grid.push_back(pool.grid[src.below(pool.grid.size())]);
    else if (kind == FaceKind::TooFew || src.chance(5))
      in.grid.push_back(basis[src.below(basis.size())]);
    else
      in.grid.push_back(random_affine_any<n>(src, basis, in.exact));
  }
  if (kind == FaceKind::NotPlanar) {
    auto& g = in.grid[src.below(in.grid.size())];
    g = nudged<n>(src, g, in.exact);
  }
  for (const auto& g : in.grid) in.pts.push_back(to_point<n>(pool.frame, g, in.exact));
  if (kind == FaceKind::NonFinite) {
    static constexpr double kBad[] = {std::numeric_limits<double>::quiet_NaN(), HUGE_VAL, -HUGE_VAL};
    in.pts[src.below(in.pts.size())][src.below(n)] = kBad[src.below(3)];
    in.exact = false;
  }
  return in;
}

// `span` points from the pool's grid (or fresh small ones), then the rest.
template <std::size_t n>
FaceInput<n> random_face_input(Source& src, const Pool<n>& pool, FaceKind kind) {
  const std::size_t span = kind == FaceKind::Degenerate || kind == FaceKind::TooFew ? n - 1 : n;
  std::vector<GridPoint<n>> basis;
  for (std::size_t i = 0; i < span; ++i)
    basis.push_back(src.chance(3) ? random_grid_point<n>(src, 3) : pool.grid[src.below(pool.grid.size())]);
  return face_from_basis<n>(src, pool, basis, kind);
}

template <std::size_t n>
FaceInput<n> random_face_input(Source& src, const Pool<n>& pool) {
  static constexpr FaceKind kKinds[] = {FaceKind::Regular,   FaceKind::Regular, FaceKind::Regular,
                                        FaceKind::Regular,   FaceKind::Degenerate, FaceKind::NotPlanar,
                                        FaceKind::TooFew,    FaceKind::NonFinite,  FaceKind::Loose};
  return random_face_input<n>(src, pool, kKinds[src.below(9)]);
}

}  // namespace nvis::fuzz
