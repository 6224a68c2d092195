#pragma once
// The root of the visibility structure: the lines from A to B as the pieces
// of their minimal polytope (Theorem 4; an interior pair is cut into 2 or 4
// regular/boundary pairs, Sect. 4.3.5). Each piece also records on which side
// of H_A its part of B lies (sigma_a) and on which side of H_B its part of A
// lies (sigma_b): for a line a -> b of the piece, a point x = a + t (b - a)
// has sign(alpha(x)) = sign(t) sigma_a and sign(beta(x)) = sign(1 - t)
// sigma_b, so x is on the open segment (a, b) iff sigma_a alpha(x) > 0 and
// sigma_b beta(x) > 0 (the wedge between H_A and H_B that holds the shaft).
#include <cstddef>
#include <vector>

#include "nvis/polytope/minimal_polytope.hpp"

namespace nvis {

template <class K, std::size_t n>
struct ShaftPiece {
  LineCone<K, n> cone;
  std::vector<HVec<K, n>> a, b;  // vertices of the parts of A and B
  int sigma_a = 1, sigma_b = 1;
  std::size_t pair = 0;  // which regular/boundary pair
};

template <class K, std::size_t n>
struct Shaft {
  Face<n> A, B;
  HVec<K, n> ha, hb;  // covectors of H_A and H_B (face_pair.hpp)
  Configuration configuration = Configuration::Regular;
  std::vector<ShaftPiece<K, n>> pieces;
  std::vector<std::size_t> cones_in_pair;
  // Inward facet covectors of conv(A u B), which holds every segment from
  // A to B: an occluder on the closed outer side of one of them meets the
  // segments only on their boundary (blocker.hpp culls it).
  std::vector<HVec<K, n>> hull;
};

namespace detail {

// The strict side of a part that lies on one closed side of h.
template <class K, std::size_t n>
int strict_side(const HVec<K, n>& h, const std::vector<HVec<K, n>>& pts) {
  const Sides s = sides_of<K, n + 1>(h, pts);
  return s.positive ? 1 : -1;
}

}  // namespace detail

// The shaft without its pieces: the faces, their hyperplanes and
// configuration (p = classify(A, B)), and the facets of conv(A u B), which
// are all that the n-space test of blocked.hpp needs.
template <class K, std::size_t n>
Shaft<K, n> shaft_frame(const Face<n>& A, const Face<n>& B, const FacePair<K, n>& p) {
  Shaft<K, n> s{A, B, p.ha, p.hb, p.configuration, {}, {}, {}};
  std::vector<HVec<K, n>> ab = p.a;
  ab.insert(ab.end(), p.b.begin(), p.b.end());
  s.hull = Cone<n + 1, K>::hull(ab).facets();
  return s;
}

// The pieces of a frame made from p (Theorem 4; Sect. 4.3.5).
template <class K, std::size_t n>
void add_pieces(Shaft<K, n>& s, const FacePair<K, n>& p) {
  std::size_t pair = 0;
  for (const auto& [a, b] : regular_pairs<K, n>(s.A, s.B, p)) {
    std::vector<LineCone<K, n>> cones;
    pointed_pieces<line_space_dim<n>, K>(line_generators<K, n>(a, b), cones);
    const int sa = detail::strict_side<K, n>(p.ha, b), sb = detail::strict_side<K, n>(p.hb, a);
    for (auto& c : cones) s.pieces.push_back({std::move(c), a, b, sa, sb, pair});
    s.cones_in_pair.push_back(cones.size());
    ++pair;
  }
}

template <class K, std::size_t n>
Shaft<K, n> make_shaft(const Face<n>& A, const Face<n>& B) {
  const FacePair<K, n> p = classify<K, n>(A, B);
  Shaft<K, n> s = shaft_frame<K, n>(A, B, p);
  add_pieces<K, n>(s, p);
  return s;
}

}  // namespace nvis
