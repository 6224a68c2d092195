#pragma once
// Building protocol queries in tests, and an independent oracle for `side`.
#include <cstddef>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace nvis_test {

using json = nlohmann::json;
using Coords = std::vector<double>;

inline json side_query(const Coords& p, const Coords& q, const std::vector<Coords>& flat) {
  return {{"op", "side"}, {"line", {p, q}}, {"flat", flat}};
}

inline json stabs_query(const Coords& p, const Coords& q, const std::vector<Coords>& face) {
  return {{"op", "stabs"}, {"line", {p, q}}, {"face", face}};
}

inline json with_kernel(json query, const std::string& kernel) {
  query["kernel"] = kernel;
  return query;
}

// e_i of R^n scaled by s (the origin when i == n).
inline Coords axis_point(std::size_t n, std::size_t i, double s = 1) {
  Coords p(n, 0.0);
  if (i < n) p[i] = s;
  return p;
}

// The sign of the determinant of a small integer matrix, by fraction-free
// (Bareiss) elimination in 128-bit integers: exact while the minors fit,
// which holds for the test's coordinates of at most a few units in 6 x 6.
inline int integer_determinant_sign(std::vector<std::vector<__int128>> m) {
  const std::size_t size = m.size();
  int sign = 1;
  __int128 previous = 1;
  for (std::size_t k = 0; k + 1 < size; ++k) {
    std::size_t pivot = k;
    while (pivot < size && m[pivot][k] == 0) ++pivot;
    if (pivot == size) return 0;
    if (pivot != k) {
      std::swap(m[pivot], m[k]);
      sign = -sign;
    }
    for (std::size_t i = k + 1; i < size; ++i)
      for (std::size_t j = k + 1; j < size; ++j) m[i][j] = (m[i][j] * m[k][k] - m[i][k] * m[k][j]) / previous;
    previous = m[k][k];
  }
  const __int128 det = m[size - 1][size - 1];
  return det == 0 ? 0 : (det > 0 ? sign : -sign);
}

}  // namespace nvis_test
