#pragma once
// Scenes for the visibility tests: axis-aligned boxes and simplices lying in
// the hyperplanes x_(n-1) = h, and an independent exact judge of one
// segment against the occluders (Theorem 3 for the line, plus the sides of
// the occluder's hyperplane for the segment).
#include <array>
#include <cstddef>
#include <cstdlib>
#include <vector>

#include "nvis/geometry/stabs.hpp"
#include "nvis/polytope/face_pair.hpp"

namespace vis_test {

// A sample count from NVIS_VIS_SAMPLES, or the small default.
inline std::size_t env_samples(std::size_t fallback) {
  const char* s = std::getenv("NVIS_VIS_SAMPLES");
  return s && *s ? static_cast<std::size_t>(std::strtoull(s, nullptr, 10)) : fallback;
}

template <std::size_t n>
using Pts = std::vector<nvis::Point<n>>;

// The (n-1)-box [lo, hi]^(n-1) x {h} (corners), or for n >= 4 the simplex
// with the box's lower corner and one vertex along each axis (keeps the
// minimal polytope small in D = 10, 15).
template <std::size_t n>
Pts<n> slab_face(double lo, double hi, double h, bool box = n <= 3) {
  Pts<n> out;
  if (box) {
    for (std::size_t m = 0; m < (std::size_t{1} << (n - 1)); ++m) {
      nvis::Point<n> p{};
      for (std::size_t i = 0; i + 1 < n; ++i) p[i] = (m >> i) & 1 ? hi : lo;
      p[n - 1] = h;
      out.push_back(p);
    }
    return out;
  }
  nvis::Point<n> base{};
  for (std::size_t i = 0; i + 1 < n; ++i) base[i] = lo;
  base[n - 1] = h;
  out.push_back(base);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    auto p = base;
    p[i] = lo + (hi - lo) * (n - 1);
    out.push_back(p);
  }
  return out;
}

// The box prod [lo_i, hi_i] of R^n: its corners, where a coordinate with
// lo_i == hi_i is fixed (so a box of one fixed coordinate is an (n-1)-face).
template <std::size_t n>
Pts<n> box(const std::array<double, n>& lo, const std::array<double, n>& hi) {
  Pts<n> out{nvis::Point<n>{}};
  for (std::size_t i = 0; i < n; ++i) {
    Pts<n> next;
    for (auto p : out) {
      p[i] = lo[i];
      next.push_back(p);
      if (hi[i] != lo[i]) {
        p[i] = hi[i];
        next.push_back(p);
      }
    }
    out = next;
  }
  return out;
}

// The same with its first coordinate range shifted.
template <std::size_t n>
Pts<n> shifted(Pts<n> f, std::size_t axis, double d) {
  for (auto& p : f) p[axis] += d;
  return f;
}

// Does the open segment (a, b) meet the closed face O? Exactly, without the
// line space: the line stabs O (interior or boundary) and a, b lie strictly
// on opposite sides of H_O. Returns -1 when the segment only grazes O's
// boundary (measure zero), which the callers skip.
template <class K, std::size_t n>
int segment_meets(const nvis::Point<n>& a, const nvis::Point<n>& b, const nvis::Face<n>& o) {
  const auto st = nvis::stabs<K, n>(a, b, o);
  if (st == nvis::Stab::Miss || st == nvis::Stab::InPlane) return 0;
  std::array<nvis::HPoint<n>, n + 1> rows;
  for (std::size_t i = 0; i < n; ++i) rows[i] = o.span[i];
  rows[n] = nvis::homogeneous<n>(a);
  const auto sa = nvis::orientation<K, n + 1>(rows);
  rows[n] = nvis::homogeneous<n>(b);
  const auto sb = nvis::orientation<K, n + 1>(rows);
  // An end on H_O: the open segment meets H_O nowhere else.
  if (sa == nvis::Sign::Zero || sb == nvis::Sign::Zero || sa == sb) return 0;
  return st == nvis::Stab::Interior ? 1 : -1;
}

// 1: occluded, 0: visible, -1: grazing something (skip).
template <class K, std::size_t n>
int judge(const nvis::Point<n>& a, const nvis::Point<n>& b, const std::vector<nvis::Face<n>>& occ) {
  bool graze = false;
  for (const auto& o : occ) {
    const int m = segment_meets<K, n>(a, b, o);
    if (m == 1) return 1;
    graze = graze || m == -1;
  }
  return graze ? -1 : 0;
}

}  // namespace vis_test
