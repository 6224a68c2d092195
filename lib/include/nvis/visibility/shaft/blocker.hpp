#pragma once
// An occluder O as the set of lines of a shaft piece that it blocks. Only
// the part O' of O inside the wedge of the piece (shaft.hpp) can meet a
// segment between A and B, and a line of the piece meets the open segment
// (a, b) in O iff it stabs O'. O' is a convex face bounded by O's flats and,
// where the wedge cuts O, by the (n-2)-flats H_O ^ H_A and H_O ^ H_B, whose
// line-space covectors are meet_covector(alpha, omega) (line_maps.hpp). All
// flats are oriented as in the proof of Theorem 3 (positive on x ^ g for x
// inside O' and g the face's off-plane point), so the blocked lines are those
// with every sign >= 0 (crossing H_O towards g) or every sign <= 0 (the other
// way): both classes are subtracted, which matters when H_O separates parts
// of A from parts of B. An occluder whose O' has no relative interior (it
// misses the wedge, or lies in H_A or H_B) blocks nothing and is culled, and
// so is one whose O' lies on the closed outer side of a facet of
// conv(A u B), the convex set holding every segment from A to B.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "nvis/geometry/flat.hpp"
#include "nvis/visibility/shaft/line_maps.hpp"
#include "nvis/visibility/shaft/shaft.hpp"

namespace nvis {

template <class K, std::size_t n>
struct Blocker {
  std::vector<LineVec<K, n>> planes;
  // planes[k] is O's boundary flat ids[k], or the clip flat H_O ^ H_A (id =
  // number of boundary flats) or H_O ^ H_B (that + 1).
  std::vector<std::uint32_t> ids;
};

// A blocker that survived culling (admit.hpp), with its occluder's index.
template <class K, std::size_t n>
struct AdmittedBlocker {
  std::uint32_t occluder;
  Blocker<K, n> blocker;
};

namespace detail {

// The closed part of conv(pts) where h >= 0, as a point set whose hull it
// is; nullopt when no point is strictly positive (no relative interior).
template <class K, std::size_t n>
std::optional<std::vector<HVec<K, n>>> clip_points(const std::vector<HVec<K, n>>& pts, const HVec<K, n>& h) {
  std::vector<Sign> s(pts.size());
  std::vector<HVec<K, n>> out;
  bool strict = false;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    s[i] = K::sign_dot(h, pts[i]);
    strict = strict || s[i] == Sign::Positive;
    if (s[i] != Sign::Negative) out.push_back(pts[i]);
  }
  if (!strict) return std::nullopt;
  for (std::size_t i = 0; i < pts.size(); ++i)
    for (std::size_t j = 0; j < pts.size(); ++j)
      if (s[i] == Sign::Positive && s[j] == Sign::Negative) out.push_back(K::combine(h, pts[i], pts[j]));
  return out;
}

template <class K, std::size_t D>
typename K::template Vec<D> oriented(const typename K::template Vec<D>& v, int sign) {
  return sign < 0 ? K::negate(v) : v;
}

}  // namespace detail

// The covectors of F's boundary flats, oriented as in the proof of
// Theorem 3: a line strictly stabs relint F iff its signs against all of
// them are strictly positive, or all strictly negative.
template <class K, std::size_t n>
Blocker<K, n> boundary_blocker(const Face<n>& F) {
  Blocker<K, n> out;
  const HPoint<n> g = F.off_plane;
  for (std::size_t k = 0; k < F.boundary.size(); ++k) {
    const Flat<n>& f = F.boundary[k];
    Sign s = Sign::Zero;
    for (std::size_t v = 0; v < F.vertices.size() && s == Sign::Zero; ++v)
      s = side<K, n>(homogeneous<n>(F.vertices[v]), g, f);
    out.planes.push_back(flat_vec<K, n>(f.points, to_int(s) * f.orientation));
    out.ids.push_back(static_cast<std::uint32_t>(k));
  }
  return out;
}

namespace detail {

// The blocker of O' = O inside the wedge wa >= 0, wb >= 0, for an O' known
// to have a relative interior: O's boundary flats, and the wedge's flats
// where the wedge cuts O.
template <class K, std::size_t n>
Blocker<K, n> clipped_blocker(const HVec<K, n>& wa, const HVec<K, n>& wb, const Face<n>& O,
                              const std::vector<HVec<K, n>>& verts) {
  Blocker<K, n> out = boundary_blocker<K, n>(O);
  const HVec<K, n> omega = hyperplane_covector<K, n>(O);
  const int og = to_int(K::sign_dot(omega, hpoint_vec<K, n>(O.off_plane)));
  const HVec<K, n>* wedge[2] = {&wa, &wb};
  for (std::size_t c = 0; c < 2; ++c) {
    if (!sides_of<K, n + 1>(*wedge[c], verts).negative) continue;  // the wedge does not cut O
    // h . (x ^ g) = w(x) omega(g) for x in H_O: positive inside O' once
    // multiplied by sign(omega(g)).
    out.planes.push_back(oriented<K, line_space_dim<n>>(meet_covector<K, n>(*wedge[c], omega), og));
    out.ids.push_back(static_cast<std::uint32_t>(O.boundary.size() + c));
  }
  return out;
}

// O's vertices kept by the wedge (clip_points by wa, then wb), or nullopt
// when O' has no relative interior.
template <class K, std::size_t n>
std::optional<std::vector<HVec<K, n>>> wedge_part(const HVec<K, n>& wa, const HVec<K, n>& wb,
                                                  const std::vector<HVec<K, n>>& verts) {
  const auto in_a = clip_points<K, n>(verts, wa);
  return in_a ? clip_points<K, n>(*in_a, wb) : std::nullopt;
}

}  // namespace detail

// The blocker of O' = O inside the wedge wa >= 0, wb >= 0 (H_A and H_B
// oriented towards the other face), or nullopt when O' is empty. An empty
// O' blocks nothing: its planes, inserted, would label occluded the lines
// through O itself, such as every line through an occluder lying in H_A
// (found by nvis-fuzz, tests/test_fuzz_found_visibility.cpp).
template <class K, std::size_t n>
std::optional<Blocker<K, n>> wedge_blocker(const HVec<K, n>& wa, const HVec<K, n>& wb, const Face<n>& O) {
  const auto verts = vertex_vecs<K, n>(O);
  if (!detail::wedge_part<K, n>(wa, wb, verts)) return std::nullopt;
  return detail::clipped_blocker<K, n>(wa, wb, O, verts);
}

// The blocker of O for one piece, or nullopt when O' is empty or, with
// `cull`, lies outside conv(A u B). With cull off, an O' outside conv(A u B)
// still gets its planes (for the node counts of the plain construction);
// no line of the piece stabs its relative interior, so they label no real
// line occluded.
template <class K, std::size_t n>
std::optional<Blocker<K, n>> make_blocker(const Shaft<K, n>& shaft, const ShaftPiece<K, n>& piece,
                                          const Face<n>& O, bool cull = true) {
  const HVec<K, n> wa = detail::oriented<K, n + 1>(shaft.ha, piece.sigma_a);
  const HVec<K, n> wb = detail::oriented<K, n + 1>(shaft.hb, piece.sigma_b);
  const auto verts = vertex_vecs<K, n>(O);
  const auto in_ab = detail::wedge_part<K, n>(wa, wb, verts);
  if (!in_ab) return std::nullopt;
  if (cull)
    for (const auto& f : shaft.hull)
      if (!sides_of<K, n + 1>(f, *in_ab).positive) return std::nullopt;  // O' outside conv(A u B)
  return detail::clipped_blocker<K, n>(wa, wb, O, verts);
}

}  // namespace nvis
