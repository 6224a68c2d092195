#pragma once
// Near-degenerate inputs at a degeneracy scale eps = 2^-k for the stability
// sweep: each input is an exactly degenerate configuration (as far as
// doubles allow) moved by a relative amount of at most eps.
//   side      n+1 points within eps of a common hyperplane
//   stabs     a simplex face and a line through a point within eps of one
//             of its boundary facets
//   classify  two simplex faces, a vertex of B within eps of H_A and A
//             clear of H_B, so the class (regular, boundary, interior) is
//             decided by that one vertex
#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

#include "nvis/geometry/face.hpp"
#include "nvis/kernels/kernels.hpp"
#include "nvis/polytope/face_pair.hpp"
#include "nvis/testing/inputs.hpp"

namespace nvis::stab {

using gen::combination;
using gen::random_simplex;

template <std::size_t n>
Point<n> nudged(gen::Rng& rng, const Point<n>& p, double eps) {
  return gen::nudge<n>(rng, p, eps);
}

template <std::size_t n>
struct SideCase {
  std::array<HPoint<n>, n + 1> rows;
};

template <std::size_t n>
SideCase<n> side_case(gen::Rng& rng, double eps) {
  const auto base = random_simplex<n>(rng);
  SideCase<n> c;
  for (auto& r : c.rows) r = homogeneous<n>(nudged<n>(rng, combination<n>(rng, base, true), eps));
  return c;
}

template <std::size_t n>
using StabsCase = gen::StabCase<n>;

template <std::size_t n>
StabsCase<n> stabs_case(gen::Rng& rng, double eps) {
  StabsCase<n> c{random_simplex<n>(rng), {}, gen::random_point<n>(rng, -2, 2)};
  const std::vector<Point<n>> facet(c.face.begin(), c.face.begin() + (n - 1));
  c.p = nudged<n>(rng, combination<n>(rng, facet, false), eps);
  return c;
}

template <std::size_t n>
struct ClassifyCase {
  std::vector<Point<n>> a, b;
};

// B's first vertex is an affine combination of A's (on H_A up to rounding),
// the others are random points; retried until A lies strictly on one side
// of H_B and B's other vertices strictly on one side of H_A (by Exact), so
// that only the first vertex is near-degenerate.
template <std::size_t n>
ClassifyCase<n> classify_case(gen::Rng& rng, double eps) {
  while (true) {
    ClassifyCase<n> c{random_simplex<n>(rng), random_simplex<n>(rng)};
    const Point<n> on = combination<n>(rng, c.a, true);
    c.b[0] = on;
    const FacePair<Exact, n> p = classify<Exact, n>(make_face<Exact, n>(c.a), make_face<Exact, n>(c.b));
    std::vector<HVec<Exact, n>> rest(p.b.begin() + 1, p.b.end());
    const Sides others = sides_of<Exact, n + 1>(p.ha, rest);
    if (p.a_against_hb.cuts() || p.a_against_hb.touches() || others.cuts() || others.touches()) continue;
    c.b[0] = nudged<n>(rng, on, eps);
    return c;
  }
}

}  // namespace nvis::stab
