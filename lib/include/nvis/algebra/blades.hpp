#pragma once
// Basis blades of the Grassmann algebra of R^N, as bit masks, and the
// compile-time tables that index them: the blades of grade G in lexicographic
// order of their index sets (e0^e1, e0^e2, ..., for G = 2).
#include <array>
#include <bit>
#include <cstddef>

namespace nvis {

constexpr std::size_t binomial(std::size_t n, std::size_t k) {
  if (k > n) return 0;
  std::size_t r = 1;
  for (std::size_t i = 1; i <= k; ++i) r = r * (n - k + i) / i;
  return r;
}

using BladeMask = unsigned;

// The masks of grade-G blades of R^N, in lexicographic order.
template <std::size_t N, std::size_t G>
constexpr std::array<BladeMask, binomial(N, G)> blade_masks() {
  std::array<BladeMask, binomial(N, G)> out{};
  std::size_t k = 0;
  // Lexicographic order of index sets = increasing order of their reversed
  // bit patterns; enumerate combinations directly.
  std::array<std::size_t, G + 1> idx{};
  for (std::size_t i = 0; i < G; ++i) idx[i] = i;
  if constexpr (G == 0) {
    out[0] = 0;
    return out;
  } else {
    while (true) {
      BladeMask m = 0;
      for (std::size_t i = 0; i < G; ++i) m |= 1u << idx[i];
      out[k++] = m;
      std::size_t i = G;
      while (i > 0 && idx[i - 1] == N - G + i - 1) --i;
      if (i == 0) break;
      ++idx[i - 1];
      for (std::size_t j = i; j < G; ++j) idx[j] = idx[j - 1] + 1;
    }
    return out;
  }
}

template <std::size_t N, std::size_t G>
constexpr std::size_t blade_index(BladeMask m) {
  constexpr auto masks = blade_masks<N, G>();
  for (std::size_t i = 0; i < masks.size(); ++i)
    if (masks[i] == m) return i;
  return masks.size();
}

// Sign of the geometric product of basis blades e_A e_B in a Euclidean
// basis: (-1)^(number of pairs a in A, b in B with b < a). For disjoint A, B
// it is the sign of e_A ^ e_B against e_(A|B); for A within B it is the sign
// of the left contraction e_A _| e_B against e_(B\A).
constexpr int reorder_sign(BladeMask a, BladeMask b) {
  int swaps = 0;
  for (unsigned i = 0; i < 32; ++i)
    if (a & (1u << i)) swaps += std::popcount(b & ((1u << i) - 1u));
  return (swaps & 1) ? -1 : 1;
}

}  // namespace nvis
