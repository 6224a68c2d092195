#pragma once
// Pairs of faces for the minimal polytope, built to land on the
// configurations of Sect. 4.3.4-4.3.5 and their degenerate edges: B sharing
// k = 1 .. n-1 of A's basis points (a vertex, an edge, ...); B with points
// exactly in H_A (on A's vertices, edges, interior, or outside A), so that
// H_A touches or cuts B at a vertex, an edge or inside; B a translate of A
// (parallel hyperplanes), or a translate nudged by 2^-1 .. 2^-60 (nearly
// parallel); and B in general position.
#include <cstddef>
#include <utility>
#include <vector>

#include "nvis_fuzz/gen_faces.hpp"

namespace nvis::fuzz {

template <std::size_t n>
std::vector<GridPoint<n>> basis_of(Source& src, const Pool<n>& pool) {
  std::vector<GridPoint<n>> b;
  for (std::size_t i = 0; i < n; ++i)
    b.push_back(src.chance(3) ? random_grid_point<n>(src, 3) : pool.grid[src.below(pool.grid.size())]);
  return b;
}

// B's basis: some points shared with or lying in H_A (combinations of A's
// basis), a translate of A's, or fresh.
template <std::size_t n>
std::vector<GridPoint<n>> partner_basis(Source& src, const Pool<n>& pool, const std::vector<GridPoint<n>>& a,
                                        bool& exact) {
  std::vector<GridPoint<n>> b = basis_of<n>(src, pool);
  switch (src.below(4)) {
    case 0: {  // share k points
      const std::size_t k = 1 + src.below(n - 1);
      for (std::size_t i = 0; i < k; ++i) b[i] = a[src.below(n)];
      break;
    }
    case 1: {  // k points in H_A
      const std::size_t k = 1 + src.below(n - 1);
      for (std::size_t i = 0; i < k; ++i) b[i] = random_affine_any<n>(src, a, exact);
      break;
    }
    case 2: {  // a translate, maybe nudged
      GridPoint<n> t = random_grid_point<n>(src, 3);
      for (std::size_t i = 0; i < n; ++i) {
        b[i] = affine<n, 3>({a[i], t, GridPoint<n>{}}, {1, 1, -1}, 0, exact);
        if (src.chance(2 * n)) b[i] = nudged<n>(src, b[i], exact);
      }
      break;
    }
    default: break;
  }
  return b;
}

template <std::size_t n>
std::pair<FaceInput<n>, FaceInput<n>> random_face_pair(Source& src, const Pool<n>& pool) {
  const auto a = basis_of<n>(src, pool);
  bool exact = pool.exact;
  const auto b = partner_basis<n>(src, pool, a, exact);
  // Few extra points in n = 4, 5: the polytope of two simplices already has
  // 16 and 25 vertices there.
  constexpr std::size_t extra = n <= 3 ? 4 : (n == 4 ? 1 : 0);
  auto fa = face_from_basis<n>(src, pool, a, FaceKind::Regular, extra);
  auto fb = face_from_basis<n>(src, pool, b, FaceKind::Regular, extra);
  fb.exact = fb.exact && exact;
  return {std::move(fa), std::move(fb)};
}

}  // namespace nvis::fuzz
