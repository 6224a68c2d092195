#pragma once
// Input-level predicates: orientation of n+1 homogeneous rows, side of a line
// against an oriented (n-2)-flat, and the same side read in the line space as
// h_F . L (Theorem 2), which must equal it exactly.
#include <array>
#include <cstddef>
#include <string>

#include "nvis/geometry/flat.hpp"
#include "nvis/geometry/line_space.hpp"
#include "nvis/geometry/orientation.hpp"
#include "nvis_fuzz/compare.hpp"
#include "nvis_fuzz/format.hpp"
#include "nvis_fuzz/gen_points.hpp"

namespace nvis::fuzz {

template <std::size_t n>
using Rows = std::array<HPoint<n>, n + 1>;

template <std::size_t n>
std::string describe_rows(const Rows<n>& rows) {
  std::string s = "rows {";
  for (const auto& r : rows) s += hex(r) + " ";
  return s + "}";
}

template <std::size_t n>
void check_orientation(Source& src, Report& rep, const Pool<n>& pool) {
  Rows<n> rows;
  for (auto& r : rows) r = random_row<n>(src, pool);
  compare_signs(
      rep, named<n>("orientation"),
      [&](auto k) { return orientation<typename decltype(k)::type, n + 1>(rows); },
      [&] { return describe_rows<n>(rows); });
}

// rows[0], rows[1] are the line's points, the rest the flat's.
template <std::size_t n>
void check_side(Source& src, Report& rep, const Pool<n>& pool) {
  Rows<n> rows;
  for (auto& r : rows) r = homogeneous<n>(pool.pts[src.below(pool.pts.size())]);
  Flat<n> flat;
  for (std::size_t i = 0; i + 1 < n; ++i) flat.points[i] = rows[i + 2];
  flat.orientation = src.chance(2) ? 1 : -1;
  const auto describe = [&] { return describe_rows<n>(rows) + " orientation " + std::to_string(flat.orientation); };
  compare_signs(
      rep, named<n>("side"),
      [&](auto k) { return side<typename decltype(k)::type, n>(rows[0], rows[1], flat); }, describe);
  const auto dual_side = [&](auto k) {
    using K = typename decltype(k)::type;
    return K::sign_dot(flat_vec<K, n>(flat.points, flat.orientation), line_vec<K, n>(rows[0], rows[1]));
  };
  compare_signs(rep, named<n>("side_dual"), dual_side, describe);
  rep.ran(named<n>("theorem2"));
  if (dual_side(KernelTag<Exact>{}) != side<Exact, n>(rows[0], rows[1], flat))
    rep.fail(named<n>("theorem2"), "h_F . L differs from side(L, F) on " + describe());
}

}  // namespace nvis::fuzz
