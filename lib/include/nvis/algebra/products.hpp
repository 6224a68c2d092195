#pragma once
// Exterior product, left contraction, pseudoscalar, the duality of Theorem 2
// (delta(l) = l _| I) and the inner product of bivectors.
#include <array>
#include <cstddef>

#include "nvis/algebra/blades.hpp"
#include "nvis/algebra/kvector.hpp"

namespace nvis {

namespace detail {

struct ProductTerm {
  unsigned short i, j, k;
  signed char s;
};

// Which pairs of basis blades a product keeps, and the blade it gives.
// Exterior: disjoint blades join (a | b). Left contraction a _| b: a must
// lie in b, leaving b minus a (b & ~a). The sign is the reordering sign.
struct WedgeRule {
  static constexpr bool keeps(BladeMask a, BladeMask b) { return (a & b) == 0; }
  static constexpr BladeMask result(BladeMask a, BladeMask b) { return a | b; }
};
struct ContractionRule {
  static constexpr bool keeps(BladeMask a, BladeMask b) { return (a & b) == a; }
  static constexpr BladeMask result(BladeMask a, BladeMask b) { return b & ~a; }
};

// The nonzero terms e_i (op) e_j = s e_k of a product of grades GA and GB
// whose result has grade GR.
template <std::size_t N, std::size_t GA, std::size_t GB, std::size_t GR, class Rule>
constexpr auto product_table() {
  constexpr auto ma = blade_masks<N, GA>();
  constexpr auto mb = blade_masks<N, GB>();
  constexpr std::size_t count = [] {
    std::size_t c = 0;
    for (auto a : blade_masks<N, GA>())
      for (auto b : blade_masks<N, GB>())
        if (Rule::keeps(a, b)) ++c;
    return c;
  }();
  std::array<ProductTerm, count> t{};
  std::size_t c = 0;
  for (std::size_t i = 0; i < ma.size(); ++i)
    for (std::size_t j = 0; j < mb.size(); ++j)
      if (Rule::keeps(ma[i], mb[j]))
        t[c++] = {static_cast<unsigned short>(i), static_cast<unsigned short>(j),
                  static_cast<unsigned short>(blade_index<N, GR>(Rule::result(ma[i], mb[j]))),
                  static_cast<signed char>(reorder_sign(ma[i], mb[j]))};
  return t;
}

template <std::size_t N, std::size_t GA, std::size_t GB>
constexpr auto wedge_table() {
  return product_table<N, GA, GB, GA + GB, WedgeRule>();
}

template <std::size_t N, std::size_t GA, std::size_t GB>
constexpr auto contraction_table() {
  return product_table<N, GA, GB, GB - GA, ContractionRule>();
}

}  // namespace detail

// a ^ b: the join of the subspaces, zero when they meet (Property 1).
template <std::size_t N, std::size_t GA, std::size_t GB, class T>
KVector<N, GA + GB, T> wedge(const KVector<N, GA, T>& a, const KVector<N, GB, T>& b) {
  static_assert(GA + GB <= N, "the exterior product would exceed the pseudoscalar's grade");
  static constexpr auto table = detail::wedge_table<N, GA, GB>();
  KVector<N, GA + GB, T> r;
  for (const auto& t : table) {
    if (t.s > 0)
      r.c[t.k] += a.c[t.i] * b.c[t.j];
    else
      r.c[t.k] -= a.c[t.i] * b.c[t.j];
  }
  return r;
}

// (a ^ b).c[k] alone: the terms of one blade of the product, a fifth (n = 4)
// or a fifteenth (n = 5) of the whole for two bivectors, where a predicate
// needs one component (grassmann.hpp).
template <std::size_t N, std::size_t GA, std::size_t GB, class T>
T wedge_component(const KVector<N, GA, T>& a, const KVector<N, GB, T>& b, std::size_t k) {
  static_assert(GA + GB <= N, "the exterior product would exceed the pseudoscalar's grade");
  static constexpr auto table = detail::wedge_table<N, GA, GB>();
  T r(0);
  for (const auto& t : table) {
    if (t.k != k) continue;
    if (t.s > 0)
      r += a.c[t.i] * b.c[t.j];
    else
      r -= a.c[t.i] * b.c[t.j];
  }
  return r;
}

// a _| b, the left contraction (Dorst, Fontijne and Mann, Sect. 3.3).
template <std::size_t N, std::size_t GA, std::size_t GB, class T>
KVector<N, GB - GA, T> left_contraction(const KVector<N, GA, T>& a, const KVector<N, GB, T>& b) {
  static_assert(GA <= GB, "the left contraction lowers the grade of its right argument");
  static constexpr auto table = detail::contraction_table<N, GA, GB>();
  KVector<N, GB - GA, T> r;
  for (const auto& t : table) {
    if (t.s > 0)
      r.c[t.k] += a.c[t.i] * b.c[t.j];
    else
      r.c[t.k] -= a.c[t.i] * b.c[t.j];
  }
  return r;
}

// I = e0 ^ e1 ^ ... ^ e(N-1).
template <std::size_t N, class T>
KVector<N, N, T> pseudoscalar() {
  KVector<N, N, T> i;
  i.c[0] = T(1);
  return i;
}

// delta(l) = l _| I (Theorem 2): a G-vector to an (N-G)-vector.
template <std::size_t N, std::size_t G, class T>
KVector<N, N - G, T> dual(const KVector<N, G, T>& l) {
  return left_contraction(l, pseudoscalar<N, T>());
}

// The Euclidean inner product of two G-vectors, sum of coordinate products.
// For bivectors, L1 ^ delta(L2) = -(L1 . L2) I: the contraction of two
// bivectors is minus this product, and Theorem 2 holds up to that fixed sign.
template <std::size_t N, std::size_t G, class T>
T inner(const KVector<N, G, T>& a, const KVector<N, G, T>& b) {
  T s = 0;
  for (std::size_t i = 0; i < a.size; ++i) s += a.c[i] * b.c[i];
  return s;
}

// The coordinate of an N-vector on I.
template <std::size_t N, class T>
const T& pseudoscalar_coordinate(const KVector<N, N, T>& p) {
  return p.c[0];
}

}  // namespace nvis
