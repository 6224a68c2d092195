#pragma once
// Pre-generated benchmark inputs: a fixed number of cases per dimension and
// input class, made once (never inside a timed loop) and cycled through by
// the benchmarks. The seed is NVIS_SEED (default 1), so runs are repeatable.
#include <array>
#include <cstddef>
#include <vector>

#include "nvis/geometry/face.hpp"
#include "nvis/geometry/flat.hpp"
#include "nvis/kernels/exact.hpp"
#include "nvis/testing/inputs.hpp"

namespace nvis::bench {

// A power of two, so the cycling index is a mask.
inline constexpr std::size_t num_cases = 1024;

inline gen::Rng case_rng(std::size_t n, gen::InputClass c, std::size_t salt) {
  return gen::Rng(gen::env_u64("NVIS_SEED", 1) * 1000003u + n * 101u + static_cast<std::size_t>(c) * 7u +
                  salt);
}

// side(p ^ q, F): p, q and the flat's n-1 points are the n+1 rows.
template <std::size_t n>
struct SideCase {
  HPoint<n> p, q;
  Flat<n> flat;
};

template <std::size_t n>
SideCase<n> side_case(const std::array<HPoint<n>, n + 1>& rows) {
  SideCase<n> s{rows[0], rows[1], {}};
  for (std::size_t i = 0; i + 1 < n; ++i) s.flat.points[i] = rows[i + 2];
  return s;
}

template <std::size_t n>
const std::vector<std::array<Point<n>, n + 1>>& point_cases(gen::InputClass c) {
  static std::array<std::vector<std::array<Point<n>, n + 1>>, gen::all_classes.size()> cache;
  auto& v = cache[static_cast<std::size_t>(c)];
  if (v.empty()) {
    gen::Rng rng = case_rng(n, c, 0);
    for (std::size_t i = 0; i < num_cases; ++i) v.push_back(gen::points<n>(rng, c));
  }
  return v;
}

template <std::size_t n>
const std::vector<SideCase<n>>& side_cases(gen::InputClass c) {
  static std::array<std::vector<SideCase<n>>, gen::all_classes.size()> cache;
  auto& v = cache[static_cast<std::size_t>(c)];
  if (v.empty()) {
    for (const auto& pts : point_cases<n>(c)) {
      std::array<HPoint<n>, n + 1> rows;
      for (std::size_t i = 0; i <= n; ++i) rows[i] = homogeneous<n>(pts[i]);
      v.push_back(side_case<n>(rows));
    }
  }
  return v;
}

// The face as K builds it; where a floating kernel rejects a valid face
// (products overflowing at 1e300), the face as Exact builds it, so that
// every kernel gets the same cases.
template <class K, std::size_t n>
Face<n> face_or_exact(const std::vector<Point<n>>& pts) {
  try {
    return make_face<K, n>(pts);
  } catch (const Error&) {
    return make_face<Exact, n>(pts);
  }
}

// A face built with kernel K (as an application would) and a line.
template <std::size_t n>
struct StabInput {
  Face<n> face;
  Point<n> p, q;
};

template <class K, std::size_t n>
const std::vector<StabInput<n>>& stab_cases(gen::InputClass c) {
  static std::array<std::vector<StabInput<n>>, gen::all_classes.size()> cache;
  auto& v = cache[static_cast<std::size_t>(c)];
  if (v.empty()) {
    gen::Rng rng = case_rng(n, c, 1);
    for (std::size_t i = 0; i < num_cases; ++i) {
      const auto s = gen::stab_case<n>(rng, c);
      v.push_back({face_or_exact<K, n>(s.face), s.p, s.q});
    }
  }
  return v;
}

}  // namespace nvis::bench
