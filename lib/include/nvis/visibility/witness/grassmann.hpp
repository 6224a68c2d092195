#pragma once
// Deciding, without square roots, that an open cell of the line space holds
// no real line. A bivector x is a line iff x ^ x = 0 (Theorem 1); every
// component c of the 4-vector x ^ x is a quadratic form q_c(x) whose polar
// form is b_c(u, v) = (u ^ v)_c (the wedge of bivectors is symmetric). A
// point x of the open cell is a combination sum l_i v_i of all its vertices
// with every l_i > 0, so q_c(x) = sum_ij l_i l_j b_c(v_i, v_j). If for some c
// every b_c(v_i, v_j) (i <= j) is >= 0 and one is > 0, then q_c(x) > 0 on the
// whole open cell (likewise with the signs reversed): the cell holds no real
// line, and its closure holds real lines only on its boundary, a set of
// measure zero on the Grassmannian. For n = 2 every bivector is a line and
// the test never succeeds. docs/visibility.md has the argument in full.
//
// The converse, meets_grassmannian, proves that an open cell holds real
// lines in a set of positive measure without finding one. For n = 2 every
// bivector is a line, so every open cell does. For n = 3 the lines are the
// zeros of the one Pluecker form q (x ^ x = q(x) e_0123): if q takes both
// signs on the closed cell, it does on the open one (dense in it), which is
// connected, so q vanishes at some x != 0 inside; there q's gradient 2 *x
// (its Hodge dual) is not zero, so {q = 0} is a smooth hypersurface near x
// and meets the open cell in an open piece of the Grassmannian. The signs
// are looked for on the segments between two vertices, where
// q((1 - t) v_i + t v_j) = (1 - t)^2 q_ii + 2 t (1 - t) b_ij + t^2 q_jj:
// positive somewhere on [0, 1] iff q_ii > 0, q_jj > 0, or b_ij > 0 and
// b_ij^2 > q_ii q_jj (likewise negative). For n > 3 the lines are the
// common zeros of several forms and no such argument is used.
#include <array>
#include <cstddef>
#include <type_traits>
#include <utility>
#include <vector>

#include "nvis/algebra/products.hpp"
#include "nvis/kernels/budget.hpp"
#include "nvis/kernels/filtered.hpp"
#include "nvis/polytope/minimal_polytope.hpp"

namespace nvis {

namespace detail {

// Does the polar form b_c take one kind of nonzero sign on every pair of
// vertices (i <= j), and no other? The kernel's cheap stage goes first over
// every pair and the dearer stages only over the pairs it left unsure, while
// one kind is still missing: most components show both kinds at once, and
// on far or widely scaled frames (nvis-fuzz n = 4, seed 1, case 10) an
// unsure pair costs an exact product of numbers of thousands of bits.
template <class K, std::size_t n>
bool one_signed_component(const std::vector<LineVec<K, n>>& v, std::size_t c) {
  constexpr std::size_t N = n + 1;
  const auto polar = [c](auto, const auto& x, const auto& y) {
    using T = std::decay_t<decltype(x[0])>;
    return wedge_component(Bivector<N, T>(x), Bivector<N, T>(y), c);
  };
  bool pos = false, neg = false;
  const auto see = [&](Sign s) {
    pos = pos || s == Sign::Positive;
    neg = neg || s == Sign::Negative;
    return pos && neg;
  };
  charge_budget(v.size() * (v.size() + 1) / 2);  // budget.hpp: the pairs below
  // Reused across calls: this runs for every leaf the builder makes.
  thread_local std::vector<std::pair<std::size_t, std::size_t>> unsure;
  unsure.clear();
  if constexpr (std::is_same_v<K, Filtered>) {
    // Every pair's interval under one rounding-mode switch, which costs as
    // much as a pair's product (a cell of 40 vertices has 820 pairs).
    thread_local std::vector<std::array<Interval, line_space_dim<n>>> iv;
    iv.clear();
    for (const auto& x : v) iv.push_back(x.best());
    RoundingGuard guard;
    for (std::size_t i = 0; i < v.size(); ++i)
      for (std::size_t j = i; j < v.size(); ++j) {
        const IntervalSign s = interval_sign(polar(As<Interval>{}, iv[i], iv[j]));
        if (!s.certain) {
          unsure.emplace_back(i, j);
        } else if (see(s.sign)) {
          return false;
        }
      }
  } else {
    for (std::size_t i = 0; i < v.size(); ++i)
      for (std::size_t j = i; j < v.size(); ++j) {
        if (const auto s = K::cheap_sign_apply(polar, v[i], v[j])) {
          if (see(*s)) return false;
        } else {
          unsure.emplace_back(i, j);
        }
      }
  }
  // In a scrambled order: the pairs of one vertex are often exact zeros
  // (lines that meet), each an exact product, so a cell holding real lines
  // showed both signs only after thousands of them in vertex order.
  const std::size_t u = unsure.size(), step = u % 1000003 == 0 ? 1 : 1000003;
  for (std::size_t t = 0; t < u; ++t) {
    charge_budget();  // an exact product each
    const auto [i, j] = unsure[(t * step) % u];
    if (see(K::sign_apply(polar, v[i], v[j]))) return false;
  }
  return pos != neg;
}

}  // namespace detail

template <class K, std::size_t n>
bool misses_grassmannian(const LineCone<K, n>& cell) {
  if constexpr (n < 3) {
    return false;
  } else {
    for (std::size_t c = 0; c < binomial(n + 1, 4); ++c)
      if (detail::one_signed_component<K, n>(cell.vertices(), c)) return true;
    return false;
  }
}

namespace detail {

// Does the Pluecker form take the sign `want` on the segment [u, v] (n = 3)?
template <class K, std::size_t n>
bool takes_sign(const LineVec<K, n>& u, const LineVec<K, n>& v, Sign qu, Sign qv, Sign want) {
  if (qu == want || qv == want) return true;
  const auto form = [](auto, const auto& x, const auto& y) {
    using T = std::decay_t<decltype(x[0])>;
    return wedge(Bivector<4, T>(x), Bivector<4, T>(y)).c[0];
  };
  if (K::sign_apply(form, u, v) != want) return false;
  const auto disc = [form](auto tag, const auto& x, const auto& y) {
    using T = std::decay_t<decltype(x[0])>;
    const T b = form(tag, x, y);
    // A value, not a GMP expression that refers to dead temporaries.
    return T(T(b * b) - T(form(tag, x, x) * form(tag, y, y)));
  };
  return K::sign_apply(disc, u, v) == Sign::Positive;
}

}  // namespace detail

template <class K, std::size_t n>
bool meets_grassmannian(const LineCone<K, n>& cell) {
  if constexpr (n == 2) {
    return true;
  } else if constexpr (n == 3) {
    const auto& v = cell.vertices();
    std::vector<Sign> q;
    for (const auto& x : v)
      q.push_back(K::sign_apply(
          [](auto, const auto& y) {
            using T = std::decay_t<decltype(y[0])>;
            return wedge(Bivector<4, T>(y), Bivector<4, T>(y)).c[0];
          },
          x));
    bool pos = false, neg = false;
    for (std::size_t i = 0; i < v.size() && !(pos && neg); ++i) {
      charge_budget(v.size());  // budget.hpp
      for (std::size_t j = i; j < v.size() && !(pos && neg); ++j) {
        pos = pos || detail::takes_sign<K, n>(v[i], v[j], q[i], q[j], Sign::Positive);
        neg = neg || detail::takes_sign<K, n>(v[i], v[j], q[i], q[j], Sign::Negative);
      }
    }
    return pos && neg;
  } else {
    return false;
  }
}

}  // namespace nvis
