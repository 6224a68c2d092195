#pragma once
// The one input-level predicate: the sign of the determinant of N homogeneous
// vectors of R^N, computed as the exterior product h1 ^ h2 ^ ... ^ hN on the
// pseudoscalar (Property 2). `side` of a line PQ against an (n-2)-flat
// R1..R(n-1) is orientation(P, Q, R1, ..., R(n-1)), the protocol's `side`.
#include <array>
#include <cstddef>

#include "nvis/algebra/products.hpp"
#include "nvis/geometry/point.hpp"
#include "nvis/kernels/sign.hpp"

namespace nvis {

namespace detail {

template <class T, std::size_t N, std::size_t G>
KVector<N, N, T> wedge_rows(const KVector<N, G, T>& acc, const std::array<std::array<double, N>, N>& rows) {
  if constexpr (G == N) {
    return acc;
  } else {
    return wedge_rows<T, N, G + 1>(wedge(acc, to_vector<T>(rows[G])), rows);
  }
}

}  // namespace detail

// The determinant of the rows, in the number type T.
template <class T, std::size_t N>
T determinant(const std::array<std::array<double, N>, N>& rows) {
  return pseudoscalar_coordinate(detail::wedge_rows<T, N, 1>(to_vector<T>(rows[0]), rows));
}

template <class K, std::size_t N>
Sign orientation(const std::array<std::array<double, N>, N>& rows) {
  return K::sign([&rows](auto tag) {
    using T = typename decltype(tag)::type;
    return determinant<T, N>(rows);
  });
}

}  // namespace nvis
