#pragma once
// Whether the occluded lines have positive measure, decided in the n-space,
// exactly, without the line space. A and B are convex, so conv(A u B) is
// the union of the segments from A to B, and its interior is the union of
// the open segments from relint A to relint B (Rockafellar, Convex
// Analysis, Thm. 6.9). So occluder O blocks a set of lines of positive
// measure iff H_O is neither H_A nor H_B (a segment from A to B meets those
// only at an end) and O meets int conv(A u B) in a set open in H_O:
//  - if it does, take o in that set off H_A and H_B: o lies on an open
//    segment (a, b) with a in relint A and b in relint B, and so do the
//    lines through o' near o in H_O and a' near a in A; a line meets H_A
//    and H_O (distinct) in one point each, so this family has dimension
//    (n - 1) + (n - 1) = 2n - 2, the dimension of the lines: positive
//    measure;
//  - if it does not, every blocked segment passes through O n conv(A u B),
//    which has then no relative interior inside int conv(A u B): either
//    H_O has every vertex of A and B on one closed side (a segment through
//    H_O from that side lies in H_O), or O n conv(A u B) lies in a flat of
//    dimension n - 2, and the lines through it and A form a family of
//    dimension at most 2n - 3: measure zero.
// The test: the vertices of A and B lie strictly on both sides of H_O (so
// relint(H_O n conv) is inside int conv), and O cut by the facets of
// conv(A u B) (Shaft::hull) keeps a full-dimensional part of H_O, exactly,
// in a chart of H_O (face_chart.hpp; split drops lower-dimensional parts).
// Both labels of an answer are then settled for `occluded` by this test
// (visibility.hpp); the tree is needed only for `visible`.
#include <cstddef>
#include <vector>

#include "nvis/polytope/face_pair.hpp"
#include "nvis/visibility/region/face_chart.hpp"
#include "nvis/visibility/tree/bsp.hpp"

namespace nvis {

template <class K, std::size_t n>
bool blocks_positive_measure(const Shaft<K, n>& shaft, const Face<n>& O) {
  const HVec<K, n> h = hyperplane_covector<K, n>(O);
  const Sides a = sides_of<K, n + 1>(h, vertex_vecs<K, n>(shaft.A));
  const Sides b = sides_of<K, n + 1>(h, vertex_vecs<K, n>(shaft.B));
  // H_O = H_A (A spans it) or H_B: a segment meets it only at an end.
  if (!(a.positive || a.negative) || !(b.positive || b.negative)) return false;
  if (!((a.positive || b.positive) && (a.negative || b.negative))) return false;
  const FaceChart<K, n> chart(h);
  auto q = chart.hull(vertex_vecs<K, n>(O));
  for (const auto& f : shaft.hull) {
    auto parts = split(q, chart.covector(f));
    if (!parts.positive) return false;
    q = std::move(*parts.positive);
  }
  return true;
}

// Does some occluder block lines of positive measure between A and B? The
// shaft needs only its frame (shaft_frame), not its pieces.
template <class K, std::size_t n>
bool occluded_has_measure(const Shaft<K, n>& shaft, const std::vector<Face<n>>& occluders) {
  for (const auto& o : occluders)
    if (blocks_positive_measure<K, n>(shaft, o)) return true;
  return false;
}

template <class K, std::size_t n>
bool occluded_has_measure(const VisibilityStructure<K, n>& s) {
  return occluded_has_measure<K, n>(s.shaft, s.occluders);
}

}  // namespace nvis
