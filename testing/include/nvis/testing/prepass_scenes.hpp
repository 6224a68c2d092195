#pragma once
// Scenes for the pre-pass tests (sampled.hpp, early.hpp): random ones, with
// tilted faces and simplices spread over and beside the shaft, and grid
// ones whose half-integer occluders touch A or B, lie in their hyperplanes
// or share an (n-2)-face with the previous occluder.
#include <cmath>
#include <cstddef>

#include "nvis/testing/inputs.hpp"
#include "nvis/testing/judged_scene.hpp"
#include "nvis/testing/visibility_scenes.hpp"

namespace vis_test {

// A simplex of n points around c (radius r), or its vertices snapped to
// the half-integer grid.
template <std::size_t n>
Pts<n> simplex_around(nvis::gen::Rng& rng, const nvis::Point<n>& c, double r, bool grid) {
  Pts<n> f;
  for (std::size_t v = 0; v < n; ++v) {
    nvis::Point<n> p = c;
    for (auto& x : p)
      x = grid ? 0.5 * std::round(2 * (x + nvis::gen::uniform(rng, -r, r)))
               : x + nvis::gen::uniform(rng, -r, r);
    f.push_back(p);
  }
  return f;
}

// A and B tilted simplices (or boxes, n <= 3) near x_(n-1) = 0 and 1, with
// m random simplices between them.
template <std::size_t n>
Scene<n> random_scene(nvis::gen::Rng& rng, std::size_t m) {
  Scene<n> sc{vis_test::slab_face<n>(0, 1, 0), vis_test::slab_face<n>(0, 1, 1), {}};
  const double ta = nvis::gen::uniform(rng, -0.3, 0.3), tb = nvis::gen::uniform(rng, -0.3, 0.3);
  for (auto& p : sc.a) p[n - 1] += ta * p[0];
  for (auto& p : sc.b) p[n - 1] += tb * p[0];
  for (std::size_t k = 0; k < m; ++k) {
    nvis::Point<n> c;
    for (std::size_t i = 0; i + 1 < n; ++i) c[i] = nvis::gen::uniform(rng, -0.2, 1.2);
    c[n - 1] = nvis::gen::uniform(rng, 0.2, 0.8);
    sc.occ.push_back(simplex_around<n>(rng, c, nvis::gen::uniform(rng, 0.1, 0.4), false));
  }
  return sc;
}

// Grid scenes: A and B at heights 0 and 2, occluders with half-integer
// vertices that often touch A or B, lie in their planes, share an edge
// with the previous occluder, or pass through the faces' corners.
template <std::size_t n>
Scene<n> grid_scene(nvis::gen::Rng& rng, std::size_t m) {
  Scene<n> sc{vis_test::slab_face<n>(0, 2, 0), vis_test::slab_face<n>(0, 2, 2), {}};
  for (std::size_t k = 0; k < m; ++k) {
    nvis::Point<n> c;
    for (std::size_t i = 0; i + 1 < n; ++i)
      c[i] = 0.5 * static_cast<double>(nvis::gen::uniform_int(rng, -1, 5));
    c[n - 1] = 0.5 * static_cast<double>(nvis::gen::uniform_int(rng, 0, 4));
    Pts<n> f = simplex_around<n>(rng, c, 1.0, true);
    if (k > 0 && nvis::gen::uniform_int(rng, 0, 2) == 0)
      for (std::size_t v = 0; v + 1 < n; ++v) f[v] = sc.occ.back()[v];  // a shared (n-2)-face
    if (nvis::gen::uniform_int(rng, 0, 5) == 0)
      for (auto& p : f) p[n - 1] = 0;  // in A's hyperplane
    sc.occ.push_back(f);
  }
  return sc;
}

}  // namespace vis_test
