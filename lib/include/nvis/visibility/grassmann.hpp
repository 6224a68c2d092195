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
#include <cstddef>

#include "nvis/algebra/products.hpp"
#include "nvis/polytope/minimal_polytope.hpp"

namespace nvis {

template <class K, std::size_t n>
bool misses_grassmannian(const LineCone<K, n>& cell) {
  if constexpr (n < 3) {
    return false;
  } else {
    constexpr std::size_t N = n + 1;
    const auto& v = cell.vertices();
    for (std::size_t c = 0; c < binomial(N, 4); ++c) {
      bool pos = false, neg = false;
      for (std::size_t i = 0; i < v.size() && !(pos && neg); ++i)
        for (std::size_t j = i; j < v.size() && !(pos && neg); ++j) {
          const Sign s = K::sign_apply(
              [c](auto, const auto& x, const auto& y) {
                using T = std::decay_t<decltype(x[0])>;
                return wedge(Bivector<N, T>(x), Bivector<N, T>(y)).c[c];
              },
              v[i], v[j]);
          pos = pos || s == Sign::Positive;
          neg = neg || s == Sign::Negative;
        }
      if (pos != neg) return true;
    }
    return false;
  }
}

}  // namespace nvis
