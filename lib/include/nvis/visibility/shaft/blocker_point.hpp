#pragma once
// A point strictly inside the part of an occluder that can block a shaft
// piece: O' (the occluder clipped to the piece's wedge, blocker.hpp) cut by
// the facets of conv(A u B), computed exactly in a chart of H_O
// (face_chart.hpp) and returned as its vertex centroid, in doubles. The
// lines of the piece through such a point, from the part of A that sees B
// through it, cross relint O' between A and B: the lazy pre-pass aims its
// occluded candidates there when aiming at O's vertex centroid misses
// (sampled.hpp), as it does for an occluder that only grazes the shaft.
#include <cstddef>
#include <optional>

#include "nvis/polytope/face_pair.hpp"
#include "nvis/visibility/region/face_chart.hpp"
#include "nvis/visibility/shaft/blocker.hpp"

namespace nvis {

template <class K, std::size_t n>
std::optional<Point<n>> blocking_point(const Shaft<K, n>& shaft, const ShaftPiece<K, n>& piece,
                                       const Face<n>& O) {
  const FaceChart<K, n> chart(hyperplane_covector<K, n>(O));
  auto q = chart.hull(vertex_vecs<K, n>(O));
  const auto cut = [&](const HVec<K, n>& w) {
    auto parts = split(q, chart.covector(w));
    if (!parts.positive) return false;
    q = std::move(*parts.positive);
    return true;
  };
  if (!cut(detail::oriented<K, n + 1>(shaft.ha, piece.sigma_a))) return std::nullopt;
  if (!cut(detail::oriented<K, n + 1>(shaft.hb, piece.sigma_b))) return std::nullopt;
  for (const auto& f : shaft.hull)
    if (!cut(f)) return std::nullopt;
  return chart.centroid(q);
}

}  // namespace nvis
