#pragma once
// The interval filter of the from-point query (region.hpp) in 3-space,
// where the part of A seen from p is a set of convex polygons of A's chart.
// It runs RegionQuery's descent on interval enclosures of the tree's
// hyperplanes and of the polygons' vertices, and clips polygons
// (chart_polygon.hpp) where RegionQuery splits cones. A sign the intervals
// cannot certify is decided exactly from the lines that define the vertex
// (chart_polygon.hpp), so it takes the branches and builds the pieces the
// exact descent builds. This is geogram's filter -> exact pipeline lifted
// from one predicate to a whole query: the kernel's lazily exact vertices
// cost allocations, and a renderer asks once per pixel (seed paper, Sect.
// 5.2.1; measured in docs/shadows.md). It declines only where a node's
// hyperplane holds every line of the region (p on an occluder's
// hyperplane), which RegionQuery decides from moved points. At a pending
// leaf (lazy.hpp) it grows the tree, or takes the leaf's blockers itself.
//
// The output vertices are interval midpoints, which enclose the exact
// vertices as tightly as the kernel's own non-canonical rounding.
#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <utility>
#include <variant>
#include <vector>

#include "nvis/kernels/exact.hpp"
#include "nvis/kernels/filtered.hpp"
#include "nvis/visibility/region/chart_polygon.hpp"
#include "nvis/visibility/shaft/line_maps.hpp"
#include "nvis/visibility/tree/bsp.hpp"

namespace nvis {

// Kernels that can give an interval enclosure of a vector (the certified ones).
template <class K>
concept EnclosingKernel = requires(const typename K::template Vec<4>& v) {
  K::template first_enclosure<4>(v);
};

template <EnclosingKernel K>
class PolygonFilter {
 public:
  using Iv4 = std::array<Interval, 4>;
  using Iv6 = std::array<Interval, 6>;
  // A hyperplane of line space as the linear map P -> its restriction to
  // the lines through P, in the chart (3 x 4): a node costs 9 products of
  // an interval and a double instead of 18 of intervals.
  using Restriction = std::array<Iv4, 3>;

  struct Root {
    std::uint32_t node = 0;
    std::vector<ExactVector<3>> corners;  // the piece's part of A, in cyclic order
    std::vector<LineVec<K, 3>> cone;      // facets to clip by (pairs with several cones), or none
    int sigma_a = 1;
    std::vector<Restriction> cone_maps;  // filled by the filter
    ChartPolygon polygon;                // the corners' enclosures, filled by the filter
  };

  // `drop`, `sign`: the chart of H_A (RegionQuery::chart_covector).
  PolygonFilter(const VisibilityStructure<K, 3>& s, std::size_t drop, int sign, std::vector<Root> roots)
      : s_(s),
        ha_(K::template first_enclosure<4>(s.shaft.ha)),
        drop_(drop),
        sign_(sign),
        roots_(std::move(roots)) {
    RoundingGuard guard;
    planes_.reserve(s.planes.size());
    for (std::size_t i = 0; i < s.planes.size(); ++i) add_plane(i);
    add_blockers();
    for (auto& r : roots_) {
      for (const auto& h : r.cone) r.cone_maps.push_back(restriction(K::template first_enclosure<6>(h)));
      for (std::uint32_t i = 0; i < r.corners.size(); ++i)
        r.polygon.push_back(
            {nvis::enclosure<3>(r.corners[i]), std::int32_t(i), {}, {}, {ChartLine::Kind::RootEdge, i}});
    }
  }

  // vertex_exact() orients a meet of two lines by its last chart
  // coordinate, so the corners must be points with a positive one.
  // The restrictions of the planes a lazy tree's growth added.
  void sync() {
    RoundingGuard guard;
    for (std::size_t i = planes_.size(); i < s_.planes.size(); ++i) add_plane(i);
  }

  // The planes of the blockers that pending leaves have still to take, by
  // one index (a ChartLine of kind Blocker), with their flats' points.
  void add_blockers() {
    for (std::size_t p = 0; p < s_.blockers.size(); ++p) {
      blocker_base_.emplace_back();
      for (const auto& a : s_.blockers[p]) {
        blocker_base_.back().push_back(std::uint32_t(blocker_planes_.size()));
        for (std::size_t j = 0; j < a.blocker.planes.size(); ++j) {
          blocker_planes_.push_back(&a.blocker.planes[j]);
          blocker_points_.emplace_back();
          add_points(blocker_points_.back(), {std::uint32_t(p), a.occluder, a.blocker.ids[j]});
        }
      }
    }
  }

  ChartLine blocker_line(std::size_t piece, std::size_t k, std::size_t j) const {
    return {ChartLine::Kind::Blocker, std::uint32_t(blocker_base_[piece][k] + j)};
  }

  // The input points line l's flats pass through, or none.
  const boost::container::small_vector<std::int32_t, 4>* points_of(ChartLine l) const {
    if (l.kind == ChartLine::Kind::Plane) return &plane_points_[l.index];
    if (l.kind == ChartLine::Kind::Blocker) return &blocker_points_[l.index];
    return nullptr;
  }

  // Plane i's restriction, and the input points of its flat when it is an
  // occluder's boundary flat (for the concurrent lines of Query::signs).
  void add_plane(std::size_t i) {
    planes_.push_back(restriction(K::template first_enclosure<6>(s_.planes[i])));
    plane_points_.emplace_back();
    add_points(plane_points_.back(), s_.sources[i]);
    if (i < s_.copies.size())
      for (const PlaneSource& c : s_.copies[i]) add_points(plane_points_.back(), c);
  }

  // The ends of flat `src` (an occluder's edge) among a line's points.
  void add_points(boost::container::small_vector<std::int32_t, 4>& ids, const PlaneSource& src) {
    const auto& boundary = s_.occluders[src.occluder].boundary;
    if (src.flat >= boundary.size() || !affine_points<3>(boundary[src.flat].points)) return;
    for (const auto& h : boundary[src.flat].points) {
      const std::int32_t id = point_id(h);
      if (std::find(ids.begin(), ids.end(), id) == ids.end()) ids.push_back(id);
    }
  }

  std::int32_t point_id(const HPoint<3>& h) {
    const auto [it, added] = point_ids_.emplace(Point<3>{h[0], h[1], h[2]}, std::int32_t(point_ids_.size()));
    return it->second;
  }

  // The input point whose image both lines pass through, or -1.
  std::int32_t meet(ChartLine a, ChartLine b) const {
    const auto *pa = points_of(a), *pb = points_of(b);
    if (!pa || !pb) return -1;
    for (const std::int32_t x : *pa)
      if (std::find(pb->begin(), pb->end(), x) != pb->end()) return x;
    return -1;
  }

  // Does line l's flat pass through input point x?
  bool passes_through(ChartLine l, std::int32_t x) const {
    const auto* pl = points_of(l);
    return x >= 0 && pl && std::find(pl->begin(), pl->end(), x) != pl->end();
  }

  static bool applies(const std::vector<Root>& roots) {
    for (const auto& r : roots)
      for (const auto& c : r.corners)
        if (sgn(c[2]) <= 0) return false;
    return true;
  }

  // Inserts the next blocker of a pending leaf (RegionQuery::Expand).
  using Expand = std::function<void(std::uint32_t id)>;

  // The visible polygons from p (as RegionQuery::query_near), or nothing
  // when the query must take RegionQuery's degenerate branch, or meets a
  // pending leaf (bsp.hpp) without `expand`.
  std::optional<std::vector<ChartPolygon>> visible(const Point<3>& p, const Expand* expand = nullptr) const {
    std::vector<ChartPolygon> seen;
    if (!visible_into(p, expand, seen)) return std::nullopt;
    return seen;
  }

  // The same into `seen` (cleared first, its capacity kept): false where
  // visible() gives nothing.
  bool visible_into(const Point<3>& p, const Expand* expand, std::vector<ChartPolygon>& seen) const {
    seen.clear();
    Query q{*this, p, expand};
    RoundingGuard guard;
    const Sign ap =
        q.sign_of(dot(ha_, q.P), [&] { return Exact::sign_dot<4>(K::exact(s_.shaft.ha), q.exact_p()); });
    for (std::size_t k = 0; k < roots_.size(); ++k) {
      const Root& root = roots_[k];
      if (ap == Sign::Zero ? root.sigma_a < 0 : to_int(ap) != root.sigma_a) continue;
      q.root_ = k;
      ChartPolygon r = root.polygon;
      bool empty = false;
      for (std::uint32_t f = 0; f < root.cone.size() && !empty; ++f)
        if (!q.clip_positive(r, {ChartLine::Kind::ConeFacet, f}, k, empty)) return false;
      if (!empty && !q.descend(root.node, r, k, seen)) return false;
    }
    return true;
  }

 private:
  template <std::size_t D>
  static Interval dot(const std::array<Interval, D>& a, const std::array<Interval, D>& b) {
    Interval s = a[0] * b[0];
    for (std::size_t i = 1; i < D; ++i) s += a[i] * b[i];
    return s;
  }

  // One query's state: the point, and the exact data of its rare exact signs.
  struct Query {
    const PolygonFilter& f;
    Iv4 P;
    std::optional<ExactVector<4>> P_exact;
    // Stable references; created on the first exact sign (most queries have none).
    struct ExactLine {
      ChartLine line;
      std::size_t piece;  // SIZE_MAX for a line of every piece
      ExactVector<3> value;
    };
    std::unique_ptr<std::deque<ExactLine>> exact_lines;
    const Expand* expand;
    std::size_t root_ = 0;  // the piece being walked

    Query(const PolygonFilter& filter, const Point<3>& p, const Expand* e)
        : f(filter), P{Interval(p[0]), Interval(p[1]), Interval(p[2]), Interval(1)}, expand(e) {}

    const ExactVector<4>& exact_p() {
      if (!P_exact) P_exact = point_vec<Exact, 3>(Point<3>{P[0].inf(), P[1].inf(), P[2].inf()});
      return *P_exact;
    }

    template <class ExactSign>
    static Sign sign_of(const Interval& d, ExactSign exact) {
      const IntervalSign s = interval_sign(d);
      if (s.certain) {
        ++filter_stats().interval_hits;
        return s.sign;
      }
      ++filter_stats().exact_calls;
      return exact();
    }

    std::array<Interval, 3> restricted(const Restriction& m) const {
      std::array<Interval, 3> u;
      for (std::size_t t = 0; t < 3; ++t) {
        Interval x = m[t][3];
        for (std::size_t l = 0; l < 3; ++l) x += times(m[t][l], P[l].inf());
        u[t] = x;
      }
      return u;
    }

    // A walk asks for the same few lines again and again (a vertex's two,
    // each cut's): they are kept, direct-mapped by index.
    std::array<Interval, 3> line_iv(ChartLine l, std::size_t root) const {
      const std::uint64_t key = (std::uint64_t(root) << 34) | (std::uint64_t(l.kind) << 32) | l.index;
      LineSlot& slot = lines[(l.index * 7 + std::size_t(l.kind)) % lines.size()];
      if (slot.key != key) {
        slot.key = key;
        if (l.kind == ChartLine::Kind::Blocker)
          slot.u = restricted(f.restriction(K::template first_enclosure<6>(*f.blocker_planes_[l.index])));
        else
          slot.u = restricted(l.kind == ChartLine::Kind::Plane ? f.planes_[l.index]
                                                               : f.roots_[root].cone_maps[l.index]);
      }
      return slot.u;
    }

    struct LineSlot {
      std::uint64_t key = ~std::uint64_t{0};
      std::array<Interval, 3> u;
    };
    mutable std::array<LineSlot, 64> lines;

    // Exact lines are computed once per query: a vertex's two lines serve
    // every later exact sign at it, and concurrent lines share a vertex.
    // A root edge or cone facet is one piece's: its index means another
    // line in the next piece, so the piece is part of the key.
    const ExactVector<3>& line_exact(ChartLine l, std::size_t root) {
      if (!exact_lines) exact_lines = std::make_unique<std::deque<ExactLine>>();
      const bool own = l.kind == ChartLine::Kind::RootEdge || l.kind == ChartLine::Kind::ConeFacet;
      const std::size_t piece = own ? root : SIZE_MAX;
      for (const ExactLine& e : *exact_lines)
        if (e.line.kind == l.kind && e.line.index == l.index && e.piece == piece) return e.value;
      const auto& c = f.roots_[root].corners;
      if (l.kind == ChartLine::Kind::RootEdge) {
        exact_lines->push_back({l, piece, cross(c[l.index], c[(l.index + 1) % c.size()])});
      } else {
        const auto& h = l.kind == ChartLine::Kind::Plane     ? f.s_.planes[l.index]
                        : l.kind == ChartLine::Kind::Blocker ? *f.blocker_planes_[l.index]
                                                             : f.roots_[root].cone[l.index];
        exact_lines->push_back({l, piece, f.chart(through(K::exact(h), exact_p()), K::exact(f.s_.shaft.ha))});
      }
      return exact_lines->back().value;
    }

    // The exact point of v, a positive multiple (its last chart coordinate,
    // the homogenizing one, is positive on A).
    ExactVector<3> vertex_exact(const ChartVertex& v, std::size_t root) {
      if (v.corner >= 0) return f.roots_[root].corners[std::size_t(v.corner)];
      const ExactVector<3>& a = line_exact(v.a, root);
      ExactVector<3> w = cross(a, line_exact(v.b, root));
      if (sgn(w[2]) < 0)
        for (auto& x : w) x = -x;
      return w;
    }

    static std::array<Interval, 3> cross_iv(const std::array<Interval, 3>& a,
                                            const std::array<Interval, 3>& b) {
      return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
    }

    // The enclosure of any chart line: a root edge is the line through two
    // corners of the piece's part of A.
    std::array<Interval, 3> any_line_iv(ChartLine l) const {
      if (l.kind != ChartLine::Kind::RootEdge) return line_iv(l, root_);
      const ChartPolygon& corners = f.roots_[root_].polygon;
      return cross_iv(corners[l.index].iv, corners[(l.index + 1) % corners.size()].iv);
    }

    // A clip's new vertex: the input point both its lines pass through the
    // image of, and the enclosure of their meet (the cross product of the
    // lines' enclosures, each a few roundings from the input), when that
    // orients it. The crossing of clip() is a combination of the edge's
    // vertices, whose enclosures widen with every clip before: after a few
    // dozen its signs were uncertain ten thousand times per image, each an
    // exact sign; this one does not widen.
    auto meeter() const {
      return [this](ChartVertex& w) {
        w.point = f.meet(w.a, w.b);
        auto x = cross_iv(any_line_iv(w.a), any_line_iv(w.b));
        const IntervalSign last = interval_sign(x[2]);
        if (!last.certain || last.sign == Sign::Zero) return false;
        if (last.sign == Sign::Negative)
          for (auto& c : x) c = -c;
        w.iv = normalized<3>(x);
        return true;
      };
    }

    auto refiner(std::size_t root) {
      return [this, root](ChartVertex& w) { w.iv = nvis::enclosure<3>(vertex_exact(w, root)); };
    }

    // The signs of line l at r's vertices into `s` (reused: a walk asks
    // at every node); false when l vanishes on r.
    bool signs(ChartLine l, const ChartPolygon& r, std::size_t root, ChartSigns& s) {
      const auto u = line_iv(l, root);
      s.dot.clear();
      s.sign.clear();
      s.exact.clear();
      s.positive = s.negative = false;
      for (const ChartVertex& v : r) {
        // The image of an input point lies on every line of a flat through
        // that point: an exact zero, common on meshes (edges share
        // vertices), that intervals could only leave to exact arithmetic.
        if (f.passes_through(l, v.point)) {
          s.dot.push_back(Interval(0));
          s.sign.push_back(0);
          s.exact.push_back(false);
          continue;
        }
        const Interval d = vertex_dot(u, v.iv);
        s.exact.push_back(!interval_sign(d).certain);
        const Sign t = sign_of(d, [&] {
          const ExactVector<3> w = vertex_exact(v, root);
          return Exact::sign_dot<3>(line_exact(l, root), w);
        });
        s.positive = s.positive || t == Sign::Positive;
        s.negative = s.negative || t == Sign::Negative;
        s.dot.push_back(d);
        s.sign.push_back(to_int(t));
      }
      return s.positive || s.negative;
    }

    // u . v; a vertex given exactly by doubles (a corner of A) costs two
    // products per coordinate instead of an interval product's four.
    static Interval vertex_dot(const std::array<Interval, 3>& u, const std::array<Interval, 3>& v) {
      if (v[0].is_point() && v[1].is_point() && v[2].is_point())
        return times(u[0], v[0].inf()) + times(u[1], v[1].inf()) + times(u[2], v[2].inf());
      return dot(u, v);
    }

    ChartSigns scratch;  // signs() of the node being walked

    // r := its part on the positive side of the facet; `empty` when that
    // has no interior (split() gives no positive part). False: the facet
    // vanishes on r.
    bool clip_positive(ChartPolygon& r, ChartLine l, std::size_t root, bool& empty) {
      if (!signs(l, r, root, scratch)) return false;
      if (!scratch.positive) return empty = true;
      if (!scratch.negative) return true;
      ChartPolygon out;
      clip(r, scratch, l, &out, nullptr, refiner(root), meeter());
      r = std::move(out);
      return true;
    }

    // The part of r (a pending leaf's region) that the piece's blockers from
    // k on leave visible: each blocker's two classes cut off as the builder
    // would cut them from the leaf's cell (RegionQuery::through_blockers), a
    // region that nothing of is left ending its walk. A receiver that few
    // pixels see is answered this way, without a tree.
    bool through_blockers(std::size_t k, const ChartPolygon& r, std::size_t root,
                          std::vector<ChartPolygon>& seen) {
      if (k == f.s_.blockers[root].size()) {
        seen.push_back(r);
        return true;
      }
      const ChartLine l = f.blocker_line(root, k, 0);
      if (!signs(l, r, root, scratch)) return false;
      if (!scratch.negative) return chain(k, 1, 1, r, root, seen);
      if (!scratch.positive) return chain(k, 1, -1, r, root, seen);
      ChartPolygon pos, neg;
      clip(r, scratch, l, &pos, &neg, refiner(root), meeter());
      return chain(k, 1, 1, pos, root, seen) && chain(k, 1, -1, neg, root, seen);
    }

    // The part of r on side `sign` of blocker k's planes before j: its parts
    // off that side of a later plane are visible to blocker k.
    bool chain(std::size_t k, std::size_t j, int sign, const ChartPolygon& r, std::size_t root,
               std::vector<ChartPolygon>& seen) {
      if (j == f.s_.blockers[root][k].blocker.planes.size()) return true;  // blocked
      const ChartLine l = f.blocker_line(root, k, j);
      if (!signs(l, r, root, scratch)) return false;
      if (sign > 0 ? !scratch.negative : !scratch.positive) return chain(k, j + 1, sign, r, root, seen);
      if (sign > 0 ? !scratch.positive : !scratch.negative) return through_blockers(k + 1, r, root, seen);
      ChartPolygon pos, neg;
      clip(r, scratch, l, &pos, &neg, refiner(root), meeter());
      return through_blockers(k + 1, sign > 0 ? neg : pos, root, seen) &&
             chain(k, j + 1, sign, sign > 0 ? pos : neg, root, seen);
    }

    bool descend(std::uint32_t id, const ChartPolygon& r, std::size_t root, std::vector<ChartPolygon>& seen) {
      const BspNode node = f.s_.nodes[id];  // a copy: expanding grows the nodes
      if (node.leaf()) {
        if (!f.s_.is_pending(id)) {
          if (node.label == Label::Visible) seen.push_back(r);
          return true;
        }
        if (!expand) return through_blockers(f.s_.pending[id], r, root, seen);
        {
          const NearestGuard nearest;  // the builder's plain double code
          (*expand)(id);
        }
        return descend(id, r, root, seen);
      }
      const ChartLine l{ChartLine::Kind::Plane, std::uint32_t(node.plane)};
      if (!signs(l, r, root, scratch)) return false;
      if (!scratch.negative) return descend(node.pos, r, root, seen);
      if (!scratch.positive) return descend(node.neg, r, root, seen);
      ChartPolygon pos, neg;
      clip(r, scratch, l, &pos, &neg, refiner(root), meeter());
      return descend(node.pos, pos, root, seen) && descend(node.neg, neg, root, seen);
    }
  };

  // through_point of line_maps.hpp, not made primitive: an exact line or
  // vertex serves a sign or two, and the gcd would cost more than the
  // larger products.
  static ExactVector<4> through(const ExactVector<6>& h, const ExactVector<4>& p) {
    constexpr auto pairs = detail::blade_pairs<4>();
    ExactVector<4> u;
    for (std::size_t k = 0; k < pairs.size(); ++k) {
      const auto [i, j] = pairs[k];
      u[i] += h[k] * p[j];
      u[j] -= h[k] * p[i];
    }
    return u;
  }

  static ExactVector<3> cross(const ExactVector<3>& a, const ExactVector<3>& b) {
    return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
  }

  // x d under upward rounding (the guard's mode): two products, no case
  // analysis of the interval's sign.
  static Interval times(const Interval& x, double d) {
    if (d >= 0) return Interval(-((-x.inf()) * d), x.sup() * d);
    return Interval(-((-x.sup()) * d), x.inf() * d);
  }

  // h . (x ^ P) = sum over blades (i, j) of h_ij (x_i P_j - x_j P_i)
  // (through_point of line_maps.hpp) as a matrix in P, each column then
  // restricted to the chart (RegionQuery::chart_covector).
  Restriction restriction(const Iv6& h) const {
    constexpr auto pairs = detail::blade_pairs<4>();
    std::array<Iv4, 4> t;  // t[l][i]: the coefficient of P_l in u_i
    for (auto& row : t) row.fill(Interval(0));
    for (std::size_t k = 0; k < pairs.size(); ++k) {
      const auto [i, j] = pairs[k];
      t[j][i] += h[k];
      t[i][j] -= h[k];
    }
    Restriction m;
    for (std::size_t l = 0; l < 4; ++l) {
      const auto c = chart(t[l], ha_);
      for (std::size_t r = 0; r < 3; ++r) m[r][l] = c[r];
    }
    return m;
  }

  // A covector u of R^4 restricted to the chart: sign (a_m u_k - u_m a_k).
  template <class V>
  auto chart(const V& u, const V& a) const {
    using T = std::decay_t<decltype(u[0])>;
    std::array<T, 3> t;
    for (std::size_t k = 0, j = 0; k < 4; ++k)
      if (k != drop_)
        t[j++] = sign_ > 0 ? T(a[drop_] * u[k] - u[drop_] * a[k]) : T(u[drop_] * a[k] - a[drop_] * u[k]);
    return t;
  }

  const VisibilityStructure<K, 3>& s_;
  std::vector<Restriction> planes_;
  // By plane: the input points its flats pass through (their ends).
  std::vector<boost::container::small_vector<std::int32_t, 4>> plane_points_;
  // The pending leaves' blockers' planes (add_blockers), by Blocker index.
  std::vector<std::vector<std::uint32_t>> blocker_base_;
  std::vector<const LineVec<K, 3>*> blocker_planes_;
  std::vector<boost::container::small_vector<std::int32_t, 4>> blocker_points_;
  std::map<Point<3>, std::int32_t> point_ids_;
  Iv4 ha_;
  std::size_t drop_ = 0;
  int sign_ = 1;
  std::vector<Root> roots_;
};

// RegionQuery's filter member: the filter where it applies, else nothing.
template <class K, std::size_t n>
struct FilterFor {
  using type = std::monostate;
};

template <EnclosingKernel K>
struct FilterFor<K, 3> {
  using type = PolygonFilter<K>;
};

}  // namespace nvis
