#pragma once
// Cutting a convex (n-1)-face along a hyperplane of the n-space (Sect.
// 4.3.5): the closed parts on each side, as convex polytopes given by their
// vertices, homogeneous kernel vectors. The vertices of a part are the face's
// vertices on that closed side and the points where the hyperplane crosses the
// face's edges (K::combine, a positive combination of the edge's ends, so
// every vertex keeps a positive homogeneous coordinate).
#include <cstddef>
#include <optional>
#include <utility>
#include <vector>

#include "nvis/geometry/face.hpp"
#include "nvis/polytope/face_pair.hpp"

namespace nvis {

// The edges of the face: vertex pairs whose smallest common face has no other
// vertex, i.e. no other vertex lies on every boundary flat both lie on (the
// combinatorial adjacency test, exact given the face's facets).
template <class K, std::size_t n>
std::vector<std::pair<std::size_t, std::size_t>> face_edges(const Face<n>& f) {
  const std::size_t m = f.vertices.size();
  std::vector<std::vector<bool>> on(m, std::vector<bool>(f.boundary.size()));
  for (std::size_t i = 0; i < m; ++i)
    for (std::size_t j = 0; j < f.boundary.size(); ++j)
      on[i][j] = detail::in_plane_side<K, n>(f.boundary[j].points, homogeneous<n>(f.vertices[i]), f.off_plane) ==
                 Sign::Zero;
  std::vector<std::pair<std::size_t, std::size_t>> edges;
  for (std::size_t u = 0; u < m; ++u)
    for (std::size_t w = u + 1; w < m; ++w) {
      bool blocked = false;
      for (std::size_t z = 0; z < m && !blocked; ++z) {
        if (z == u || z == w) continue;
        bool covers = true;
        for (std::size_t j = 0; j < f.boundary.size() && covers; ++j) covers = !(on[u][j] && on[w][j]) || on[z][j];
        blocked = covers;
      }
      if (!blocked) edges.emplace_back(u, w);
    }
  return edges;
}

template <class K, std::size_t n>
struct FaceCut {
  // The closed parts where h . x >= 0 and h . x <= 0; nullopt when a part
  // has no vertex strictly on its side (empty or lower-dimensional).
  std::optional<std::vector<HVec<K, n>>> positive, negative;
};

template <class K, std::size_t n>
FaceCut<K, n> cut_face(const Face<n>& f, const HVec<K, n>& h) {
  const auto verts = vertex_vecs<K, n>(f);
  std::vector<Sign> s(verts.size());
  std::vector<HVec<K, n>> pos, neg;
  for (std::size_t i = 0; i < verts.size(); ++i) {
    s[i] = K::sign_dot(h, verts[i]);
    if (s[i] != Sign::Negative) pos.push_back(verts[i]);
    if (s[i] != Sign::Positive) neg.push_back(verts[i]);
  }
  const auto strict = [&s](Sign side) {
    for (Sign t : s)
      if (t == side) return true;
    return false;
  };
  const bool has_pos = strict(Sign::Positive), has_neg = strict(Sign::Negative);
  if (has_pos && has_neg)
    for (const auto& [u, w] : face_edges<K, n>(f)) {
      if (s[u] == Sign::Zero || s[w] == Sign::Zero || s[u] == s[w]) continue;
      const std::size_t p = s[u] == Sign::Positive ? u : w, q = p == u ? w : u;
      const auto x = K::combine(h, verts[p], verts[q]);
      pos.push_back(x);
      neg.push_back(x);
    }
  FaceCut<K, n> out;
  if (has_pos) out.positive = std::move(pos);
  if (has_neg) out.negative = std::move(neg);
  return out;
}

}  // namespace nvis
