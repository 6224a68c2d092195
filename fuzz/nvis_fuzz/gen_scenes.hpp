#pragma once
// Visibility scenes: faces A and B from the face-pair
// generator (sharing points, touching or cutting each other's hyperplane,
// parallel, in general position), and a few convex occluders of the kinds
// that break a visibility structure: random; between the faces (dyadic
// combinations of a point of A and a point of B, so inside the shaft);
// touching A or B (sharing one of its vertices or edges, the rest between);
// coplanar with A or B (combinations of its basis, overlapping it or not);
// sharing points with an earlier occluder; overlapping an earlier one (in
// its hyperplane, or a small translate of it). All on the case's dyadic
// grid, so each degeneracy is exact in doubles.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "nvis_fuzz/gen_face_pairs.hpp"

namespace nvis::fuzz {

template <std::size_t n>
struct SceneInput {
  FaceInput<n> a, b;
  std::vector<FaceInput<n>> occluders;
  std::vector<const char*> kinds;  // what each occluder was built as, for the failure report
};

template <std::size_t n>
using Basis = std::vector<GridPoint<n>>;

// A point strictly between a point of A and a point of B: weights w and
// 2^s - w, 0 < w < 2^s.
template <std::size_t n>
GridPoint<n> between_point(Source& src, const Basis<n>& a, const Basis<n>& b, bool& exact) {
  const int s = 1 + static_cast<int>(src.below(2));
  const std::int64_t w = 1 + static_cast<std::int64_t>(src.below((std::uint64_t{1} << s) - 1));
  return affine<n, 2>({a[src.below(a.size())], b[src.below(b.size())]}, {w, (std::int64_t{1} << s) - w}, s,
                      exact);
}

// Basis of an occluder that shares k = 1 .. n-1 points with `base` (its
// vertices, or points on its edges), the others between the faces.
template <std::size_t n>
Basis<n> touching(Source& src, const Basis<n>& base, const Basis<n>& a, const Basis<n>& b, bool& exact) {
  Basis<n> out;
  const std::size_t k = 1 + src.below(n - 1);
  for (std::size_t i = 0; i < k; ++i)
    out.push_back(src.chance(2) ? base[src.below(base.size())] : random_affine<n, 2>(src, base, exact));
  while (out.size() < n) out.push_back(between_point<n>(src, a, b, exact));
  return out;
}

// Basis of an occluder in the hyperplane of `base`: combinations of its
// points (so it overlaps the face or the occluder `base` spans, or not).
template <std::size_t n>
Basis<n> coplanar(Source& src, const Basis<n>& base, bool& exact) {
  Basis<n> out;
  for (std::size_t i = 0; i < n; ++i)
    out.push_back(src.chance(3) ? base[src.below(base.size())] : random_affine_any<n>(src, base, exact));
  return out;
}

// A small translate of `base` (an overlapping parallel occluder).
template <std::size_t n>
Basis<n> translate(Source& src, const Basis<n>& base, bool& exact) {
  const GridPoint<n> t = random_grid_point<n>(src, 1);
  Basis<n> out;
  for (const auto& p : base) out.push_back(affine<n, 3>({p, t, GridPoint<n>{}}, {1, 1, -1}, 0, exact));
  return out;
}

// Few occluders in n = 4, 5, whose minimal polytopes already have 16 and 25
// vertices in line spaces of dimension 10 and 15.
template <std::size_t n>
constexpr std::size_t max_occluders() {
  return n == 2 ? 4 : (n == 3 ? 3 : (n == 4 ? 2 : 1));
}

template <std::size_t n>
bool valid_face(const FaceInput<n>& f) {
  try {
    make_face<Exact, n>(f.pts);
    return true;
  } catch (const Error&) {
    return false;
  }
}

template <std::size_t n>
Basis<n> occluder_basis(Source& src, const Pool<n>& pool, std::size_t kind, const Basis<n>& a,
                        const Basis<n>& b, const std::vector<Basis<n>>& made, bool& exact) {
  const Basis<n>& earlier = made.empty() ? a : made[src.below(made.size())];
  Basis<n> o;
  switch (kind) {
    case 0:
      return basis_of<n>(src, pool);
    case 1:
      for (std::size_t j = 0; j < n; ++j) o.push_back(between_point<n>(src, a, b, exact));
      return o;
    case 2:
      return touching<n>(src, a, a, b, exact);
    case 3:
      return touching<n>(src, b, a, b, exact);
    case 4:
      return coplanar<n>(src, a, exact);
    case 5:
      return coplanar<n>(src, b, exact);
    case 6:
      return touching<n>(src, earlier, a, b, exact);
    default:
      return src.chance(2) ? coplanar<n>(src, earlier, exact) : translate<n>(src, earlier, exact);
  }
}

// Small grids make many generated point sets degenerate (too few distinct
// points, all in an (n-2)-flat), and one bad face makes the whole query an
// error, so each face is drawn again up to a few times until it is valid;
// the last draw is kept either way (the error paths are compared too).
inline constexpr int kFaceTries = 4;

// The witnesses of `visibility` were computed in doubles only, which failed
// at the extreme magnitudes of the pool's frames (2^-1000 .. 2^960, mixed
// per axis): there most queries ended in visibility.undecided. Three scenes
// in four take the frame with its exponents clamped to [-60, 60]
// (power-of-two scalings, so still exact), and one keeps it; the exact
// witness candidates (exact_witness.hpp) now decide both kinds
// (docs/fuzzing.md), and the mix is kept so that a seed's scenes stay the
// same.
template <std::size_t n>
Pool<n> scene_pool(Source& src, const Pool<n>& pool) {
  Pool<n> p = pool;
  if (src.chance(4)) return p;
  for (auto& e : p.frame.axis_exp) e = e < -60 ? -60 : (e > 60 ? 60 : e);
  p.exact = true;
  p.pts.clear();
  for (const auto& g : p.grid) p.pts.push_back(to_point<n>(p.frame, g, p.exact));
  return p;
}

// `occluders`: how many, when given (bench_query_p99.cpp asks for scene
// sizes); else up to max_occluders, drawn.
template <std::size_t n>
SceneInput<n> random_scene(Source& src, const Pool<n>& pool_in, std::optional<std::size_t> occluders = {}) {
  const Pool<n> pool = scene_pool<n>(src, pool_in);
  static constexpr const char* kKinds[] = {"random",     "between",    "touching A", "touching B",
                                           "coplanar A", "coplanar B", "sharing",    "overlapping"};
  constexpr std::size_t extra = n <= 3 ? 2 : 0;
  bool exact = pool.exact;
  Basis<n> a, b;
  SceneInput<n> s;
  for (int t = 0; t < kFaceTries; ++t) {
    a = basis_of<n>(src, pool);
    b = partner_basis<n>(src, pool, a, exact);
    s.a = face_from_basis<n>(src, pool, a, FaceKind::Regular, extra);
    s.b = face_from_basis<n>(src, pool, b, FaceKind::Regular, extra);
    if (valid_face<n>(s.a) && valid_face<n>(s.b)) break;
  }
  std::vector<Basis<n>> made;
  const std::size_t m = occluders ? *occluders : src.below(max_occluders<n>() + 1);
  for (std::size_t i = 0; i < m; ++i) {
    const std::size_t kind = src.below(8);
    Basis<n> o;
    FaceInput<n> face;
    for (int t = 0; t < kFaceTries; ++t) {
      o = occluder_basis<n>(src, pool, kind, a, b, made, exact);
      face = face_from_basis<n>(src, pool, o, FaceKind::Regular, extra);
      if (valid_face<n>(face)) break;
    }
    s.occluders.push_back(std::move(face));
    s.kinds.push_back(kKinds[kind]);
    made.push_back(std::move(o));
  }
  s.a.exact = s.a.exact && exact;
  return s;
}

}  // namespace nvis::fuzz
