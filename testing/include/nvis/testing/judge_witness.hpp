#pragma once
// An exact judge of a witness line that knows nothing of the line space,
// shared by the fuzz harness's visibility checks and the pre-pass tests
// (tests/test_visibility_sampled.cpp).
#include <cstddef>
#include <vector>

#include "nvis/geometry/stabs.hpp"
#include "nvis/visibility/witness/witness.hpp"

namespace nvis::fuzz {

// The affine side of the homogeneous point x against the covector h: the
// sign of h . x times the sign of x's homogeneous coordinate, which does not
// depend on the positive factors the kernel scales vectors by.
template <std::size_t n>
int affine_side(const HVec<Exact, n>& h, const HVec<Exact, n>& x) {
  return static_cast<int>(Exact::sign_dot(h, x)) * static_cast<int>(sign_of_coordinate<Exact, n + 1>(x, n));
}

// The independent judge of a witness line through a and b: 0 visible, 1
// occluded, -1 neither (not stabbing both faces' interiors, or grazing an
// occluder's boundary between the faces: a line strictly inside a cell can
// do neither). An occluder blocks the line's segment from H_A to H_B when the
// line stabs its interior and the segment's ends lie strictly on opposite
// sides of its hyperplane.
template <std::size_t n>
int judge_witness(const Segment<n>& w, const Face<n>& A, const Face<n>& B, const std::vector<Face<n>>& occ) {
  if (stabs<Exact, n>(w.a, w.b, A) != Stab::Interior || stabs<Exact, n>(w.a, w.b, B) != Stab::Interior)
    return -1;
  const auto l = line_vec<Exact, n>(homogeneous<n>(w.a), homogeneous<n>(w.b));
  const auto xa = meet_point<Exact, n>(l, hyperplane_covector<Exact, n>(A));
  const auto xb = meet_point<Exact, n>(l, hyperplane_covector<Exact, n>(B));
  bool graze = false;
  for (const auto& o : occ) {
    const Stab st = stabs<Exact, n>(w.a, w.b, o);
    if (st == Stab::Miss || st == Stab::InPlane) continue;
    const auto ho = hyperplane_covector<Exact, n>(o);
    if (affine_side<n>(ho, xa) * affine_side<n>(ho, xb) >= 0) continue;
    if (st == Stab::Interior) return 1;
    graze = true;
  }
  return graze ? -1 : 0;
}

}  // namespace nvis::fuzz
