#pragma once
// A convex polygon of A's chart (region_filter.hpp) whose vertices carry
// interval enclosures and their provenance. A vertex is a point of A (the
// root polygon's corners) or the meet of two lines of the chart: the line
// its polygon edge lies on, and the clipping line that cut it. Each vertex
// also names the line of the edge to the next vertex. So a sign that the
// intervals cannot certify is decided exactly from input data alone, as a
// 3x3 determinant of exact lines, without a chain of constructions.
// Such signs are common, not rare: the lines of two edges of a mesh that
// share a vertex v meet exactly where the line from p through v meets A.
#include <array>
#include <boost/container/small_vector.hpp>
#include <cstdint>

#include "nvis/kernels/interval.hpp"

namespace nvis {

// A line of the chart: a node's hyperplane restricted to the lines through
// p, a facet of the root's cone restricted the same way, the edge of the
// root polygon from corner `index` to the next corner, or a plane of a
// blocker that a pending leaf has still to take (region_filter.hpp).
struct ChartLine {
  enum class Kind : std::uint8_t { Plane, ConeFacet, RootEdge, Blocker };
  Kind kind = Kind::Plane;
  std::uint32_t index = 0;
};

struct ChartVertex {
  std::array<Interval, 3> iv;
  std::int32_t corner = -1;  // index of the root corner, or -1: the meet of a and b
  ChartLine a, b;
  ChartLine next;  // the line of the edge to the next vertex
  // The input point whose image from p this vertex is, when a and b are
  // planes of two flats through it (region_filter.hpp), else -1.
  std::int32_t point = -1;
};

using ChartPolygon = boost::container::small_vector<ChartVertex, 12>;

// The signs of a line's dot products with a polygon's vertices, certain;
// `exact` where the interval held zero and the sign was decided exactly.
struct ChartSigns {
  boost::container::small_vector<Interval, 12> dot;
  boost::container::small_vector<int, 12> sign;
  boost::container::small_vector<bool, 12> exact;
  bool positive = false, negative = false;
};

namespace detail {

// The point of edge v w where the line u vanishes (signs of opposite
// strict sides): |u.v| w + |u.w| v, a positive combination; its enclosure
// holds the exact point whatever the dot products' intervals are.
inline std::array<Interval, 3> chart_crossing(const ChartVertex& v, const Interval& dv, int sv,
                                              const ChartVertex& w, const Interval& dw) {
  std::array<Interval, 3> x;
  for (std::size_t i = 0; i < 3; ++i)
    x[i] = sv > 0 ? dv * w.iv[i] - dw * v.iv[i] : dw * v.iv[i] - dv * w.iv[i];
  return normalized<3>(x);
}

}  // namespace detail

// The parts of r on the closed positive and negative sides of the line
// `cut` (Sutherland-Hodgman on a convex polygon, with the edges' lines
// kept): a vertex on the line goes to both; an edge crossing it gives a new
// vertex to both, whose next edge is the cut in the part the edge leaves.
// A crossing computed from a dot product whose interval held zero encloses
// the point only loosely (its weights' intervals hold zero too): `refine`
// replaces its enclosure by that of its exact value. meet(w) first gives a
// new vertex what its two lines tell (region_filter.hpp: the input point it
// is the image of, and an enclosure from the lines themselves, when it
// returns true; else the crossing's enclosure is taken).
template <class Refine, class Meet>
void clip(const ChartPolygon& r, const ChartSigns& s, ChartLine cut, ChartPolygon* pos, ChartPolygon* neg,
          Refine refine, Meet meet) {
  const std::size_t m = r.size();
  for (std::size_t i = 0; i < m; ++i) {
    const std::size_t j = (i + 1) % m;
    const int si = s.sign[i], sj = s.sign[j];
    for (int side : {1, -1}) {
      ChartPolygon* out = side > 0 ? pos : neg;
      if (!out || si * side < 0) continue;
      ChartVertex v = r[i];
      if (sj * side < 0 && si == 0) v.next = cut;  // the edge leaves this side at v
      out->push_back(v);
    }
    if (si * sj >= 0) continue;
    ChartVertex w{{}, -1, r[i].next, cut, r[i].next};
    if (!meet(w)) w.iv = detail::chart_crossing(r[i], s.dot[i], si, r[j], s.dot[j]);
    if (s.exact[i] || s.exact[j]) refine(w);
    // Leaving side si along r[i].next, the part of side si turns onto the cut.
    ChartVertex leave = w, enter = w;
    leave.next = cut;
    ChartPolygon* from = si > 0 ? pos : neg;
    ChartPolygon* to = si > 0 ? neg : pos;
    if (from) from->push_back(leave);
    if (to) to->push_back(enter);
  }
}

}  // namespace nvis
