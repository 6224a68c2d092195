#pragma once
// A scene of double faces and the exact judge of a witness line against it
// (judge_witness.hpp, which knows nothing of the line space),
// shared by the pre-pass and witness tests.
#include <cstddef>
#include <optional>
#include <vector>

#include "nvis/kernels/kernels.hpp"
#include "nvis/testing/judge_witness.hpp"
#include "nvis/testing/visibility_scenes.hpp"
#include "nvis/visibility/witness/witness.hpp"

namespace vis_test {

template <std::size_t n>
struct Scene {
  Pts<n> a, b;
  std::vector<Pts<n>> occ;
};

// 0 visible, 1 occluded, -1 neither.
template <std::size_t n>
int judge_line(const nvis::Segment<n>& w, const Scene<n>& sc) {
  using nvis::Exact;
  std::vector<nvis::Face<n>> occ;
  for (const auto& pts : sc.occ) occ.push_back(nvis::make_face<Exact, n>(pts));
  return nvis::fuzz::judge_witness<n>(w, nvis::make_face<Exact, n>(sc.a), nvis::make_face<Exact, n>(sc.b),
                                      occ);
}

// Both absent, or both the same two points.
template <std::size_t n>
bool same(const std::optional<nvis::Segment<n>>& x, const std::optional<nvis::Segment<n>>& y) {
  return x.has_value() == y.has_value() && (!x || (x->a == y->a && x->b == y->b));
}

}  // namespace vis_test
