#pragma once
// The minimal polytope of two convex (n-1)-faces (Theorem 4): the cone of the
// line space spanned by the lines a_i ^ b_j from the vertices of A to those of
// B. Every generator is oriented from A to B (the vertices are positive
// multiples of (x, 1), and a ^ b for a = sum alpha_i a_i, b = sum beta_j b_j,
// alpha, beta >= 0, is sum alpha_i beta_j a_i ^ b_j: Sect. 4.3.2), so the
// polytope of (B, A) is the antipode of that of (A, B). For an interior pair
// the faces are first cut along the other's hyperplane (Sect. 4.3.5) and each
// of the 2 or 4 regular/boundary pairs gets its polytope: A's parts outer, B's
// inner, the positive side of the other's hyperplane covector first. A pair
// whose cone is not pointed (faces overlapping on H_A ^ H_B) is returned as
// the pointed parts of pointed_pieces.hpp; see docs/minimal-polytope.md.
#include <array>
#include <cstddef>
#include <utility>
#include <vector>

#include "nvis/algebra/products.hpp"
#include "nvis/geometry/face.hpp"
#include "nvis/geometry/line_space.hpp"
#include "nvis/polytope/cone.hpp"
#include "nvis/polytope/face_cut.hpp"
#include "nvis/polytope/face_pair.hpp"
#include "nvis/polytope/pointed_pieces.hpp"

namespace nvis {

template <class K, std::size_t n>
using LineVec = typename K::template Vec<line_space_dim<n>>;

template <class K, std::size_t n>
using LineCone = Cone<line_space_dim<n>, K>;

// The line a ^ b through two homogeneous points, oriented from a to b.
template <class K, std::size_t n>
LineVec<K, n> join(const HVec<K, n>& a, const HVec<K, n>& b) {
  return K::template apply<line_space_dim<n>>(
      [](auto, const auto& x, const auto& y) {
        using T = std::decay_t<decltype(x[0])>;
        return wedge(Vector<n + 1, T>(x), Vector<n + 1, T>(y)).c;
      },
      a, b);
}

// The nonzero lines a_i ^ b_j (a zero one comes from a shared vertex).
template <class K, std::size_t n>
std::vector<LineVec<K, n>> line_generators(const std::vector<HVec<K, n>>& a, const std::vector<HVec<K, n>>& b) {
  std::vector<LineVec<K, n>> out;
  for (const auto& x : a)
    for (const auto& y : b) {
      auto l = join<K, n>(x, y);
      if (!detail::is_zero_vec<line_space_dim<n>, K>(l)) out.push_back(std::move(l));
    }
  return out;
}

template <class K, std::size_t n>
struct MinimalPolytope {
  Configuration configuration = Configuration::Regular;
  // One entry per regular/boundary pair (1, 2 or 4): its pointed cones
  // (one, unless the pair overlaps on H_A ^ H_B).
  std::vector<std::vector<LineCone<K, n>>> pairs;
  // The cones of all pairs, in order.
  std::vector<LineCone<K, n>> polytopes() const {
    std::vector<LineCone<K, n>> out;
    for (const auto& p : pairs) out.insert(out.end(), p.begin(), p.end());
    return out;
  }
};

// The regular/boundary pairs of Sect. 4.3.5, as vertex lists.
template <class K, std::size_t n>
std::vector<std::pair<std::vector<HVec<K, n>>, std::vector<HVec<K, n>>>> regular_pairs(const Face<n>& A, const Face<n>& B,
                                                                                      const FacePair<K, n>& p) {
  const auto parts = [](const Face<n>& f, const HVec<K, n>& h, const std::vector<HVec<K, n>>& whole, bool cut) {
    if (!cut) return std::vector<std::vector<HVec<K, n>>>{whole};
    auto c = cut_face<K, n>(f, h);
    return std::vector<std::vector<HVec<K, n>>>{std::move(*c.positive), std::move(*c.negative)};
  };
  const auto as = parts(A, p.hb, p.a, p.a_against_hb.cuts());
  const auto bs = parts(B, p.ha, p.b, p.b_against_ha.cuts());
  std::vector<std::pair<std::vector<HVec<K, n>>, std::vector<HVec<K, n>>>> out;
  for (const auto& a : as)
    for (const auto& b : bs) out.emplace_back(a, b);
  return out;
}

template <class K, std::size_t n>
MinimalPolytope<K, n> minimal_polytope(const Face<n>& A, const Face<n>& B) {
  const FacePair<K, n> p = classify<K, n>(A, B);
  MinimalPolytope<K, n> out;
  out.configuration = p.configuration;
  for (const auto& [a, b] : regular_pairs<K, n>(A, B, p)) {
    out.pairs.emplace_back();
    pointed_pieces<line_space_dim<n>, K>(line_generators<K, n>(a, b), out.pairs.back());
  }
  return out;
}

}  // namespace nvis
