#pragma once
// visible_region(structure, p): the part of A seen from a point p of B,
// exactly, as convex (n-1)-polytopes on A, and its (n-1)-volume. The lines
// from A to p are x ^ p, x in A; a node's hyperplane h restricted to them is
// the covector u . x = h . (x ^ p) of the n-space (through_point), and in a
// chart of H_A (the coordinates of R^(n+1) but one, x_m, which is fixed by
// alpha(x) = 0) it is a hyperplane of the chart. So the query descends each
// piece's tree with a convex polytope of the chart, starting from the
// piece's part of A, splitting it only at nodes whose hyperplane cuts it:
// the work is proportional to the nodes visited. A node whose hyperplane
// holds every line of the region (a flat of occluder O through p, so p lies
// in H_O) is decided for p moved within H_O across H_B, to p' = p + eps d:
// the lines from A through p' meet H_O only at p', outside the clipped O'
// (which lies on A's side of H_B), so O hides nothing from p, as the
// protocol requires (the open segments from p meet H_O nowhere).
// h . (x ^ p') has the sign of h . (x ^ d). Only if that vanishes too is
// the node decided towards B's centroid c, by the sign of h . (x ^ c).
//
// A pending leaf of an unfinished tree (bsp.hpp, lazy.hpp) holds lines that
// its blockers from pending[id] on may still block: a query either lets
// `expand` insert them into the tree (the lazy tree's growth, one thread at
// a time), or subtracts them from its region itself, splitting it by their
// planes as the builder would split the leaf (through_blockers).
//
// RegionQuery precomputes the chart and the root regions once; query() is
// const and allocates only its own data, so one RegionQuery serves many
// threads (when no query expands the tree). In 3-space a certified kernel's query first runs the interval
// filter of region_filter.hpp, which gives the same pieces without the
// kernel's lazily exact constructions, and falls back to the descent below
// only when a sign is uncertain.
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <type_traits>
#include <variant>
#include <vector>

#include "nvis/geometry/stabs.hpp"
#include "nvis/polytope/face_pair.hpp"
#include "nvis/polytope/split.hpp"
#include "nvis/visibility/region/face_chart.hpp"
#include "nvis/visibility/region/region_filter.hpp"
#include "nvis/visibility/region/volume.hpp"
#include "nvis/visibility/shaft/line_maps.hpp"
#include "nvis/visibility/tree/bsp.hpp"

namespace nvis {

template <std::size_t n>
struct VisibleRegion {
  std::vector<std::vector<Point<n>>> regions;  // convex pieces, vertices rounded to doubles
  double volume = 0;                           // (n-1)-volume, in A's chart
  double fraction = 0;                         // volume / volume of A
};

template <class K, std::size_t n>
class RegionQuery {
 public:
  using ChartVec = typename K::template Vec<n>;
  using Region = Cone<n, K>;
  using Filter = typename FilterFor<K, n>::type;
  // Inserts the next blocker of pending leaf `id` into the tree.
  using Expand = std::function<void(std::uint32_t id)>;

  // `canonical`: round output vertices from exact values (rounded()), so
  // that every certified kernel prints the same doubles. `filter`: run the
  // interval filter where it applies (off only to measure it).
  explicit RegionQuery(const VisibilityStructure<K, n>& s, bool canonical = false, bool filter = true)
      : s_(s), canonical_(canonical), chart_(s.shaft.ha) {
    for (const auto& piece : s.shaft.pieces) roots_.push_back(chart_.hull(piece.a));
    a_volume_ = volume(chart_.hull(vertex_vecs<K, n>(s.shaft.A)));
    for (const auto& v : vertex_vecs<K, n>(s.shaft.B)) centroid_ = centroid_ ? K::add(*centroid_, v) : v;
    if constexpr (n == 3 && EnclosingKernel<K>) {
      auto roots = filter_roots();
      if (filter && !canonical && PolygonFilter<K>::applies(roots))
        filter_.emplace(s, chart_.dropped(), chart_.sign(), std::move(roots));
    }
  }

  // The interval filter, when this query runs one (n = 3, a certified
  // kernel, not canonical), for tests that check it against the descent.
  const Filter* filter() const { return filter_ ? &*filter_ : nullptr; }

  VisibleRegion<n> query(const Point<n>& p) const {
    check_on_b(p);
    return query_near(p);
  }

  // After `expand` grew the tree: the filter's data for the new planes.
  void sync() {
    if constexpr (!std::is_same_v<Filter, std::monostate>)
      if (filter_) filter_->sync();
  }

  // The same without the exact on-B test, for a point that lies on B only up
  // to rounding (a renderer's hit point recomputed in doubles on B's plane,
  // which a double can rarely hit exactly): the part of A seen along the
  // lines x ^ p, x in A, which the tree classifies as it would any line.
  // `expand`, when given, grows a lazy tree where the walk meets a pending
  // leaf, and must be followed by sync() before another thread queries.
  VisibleRegion<n> query_near(const Point<n>& p, const Expand* expand = nullptr) const {
    if (!is_finite<n>(p)) throw Error("point.finite", "the point has a NaN or infinite coordinate");
    if constexpr (!std::is_same_v<Filter, std::monostate>)
      if (filter_)
        if (const auto polygons = filter_->visible(p, expand)) return from_filter(*polygons);
    const HVec<K, n> P = point_vec<K, n>(p);
    const Sign ap = K::sign_dot(s_.shaft.ha, P);
    VisibleRegion<n> out;
    std::vector<Region> seen;
    for (std::size_t k = 0; k < s_.roots.size(); ++k) {
      const auto& piece = s_.shaft.pieces[k];
      // p lies in this piece's part of B (on H_A: the pieces with sigma_a = 1).
      if (ap == Sign::Zero ? piece.sigma_a < 0 : to_int(ap) != piece.sigma_a) continue;
      std::optional<Region> r = roots_[k];
      if (s_.shaft.cones_in_pair[piece.pair] > 1) r = chart_.clip_to_cone(*r, piece.cone, P);
      const Walk w{P, piece.sigma_b, std::uint32_t(k), expand};
      if (r) descend(s_.roots[k], *r, w, seen);
    }
    for (const auto& r : seen) {
      out.regions.push_back(lift(r));
      out.volume += volume(r);
    }
    out.fraction = a_volume_ > 0 ? out.volume / a_volume_ : 0;
    return out;
  }

  // The pieces of query_near(p), each told to f as a vector of its vertices
  // on A, without the allocations of a VisibleRegion: a renderer asks once
  // per pixel. The vector is reused from one piece to the next.
  template <class F>
  void visit_near(const Point<n>& p, F&& f) const {
    if constexpr (!std::is_same_v<Filter, std::monostate>) {
      thread_local std::vector<ChartPolygon> seen;
      thread_local std::vector<Point<n>> lifted;
      if (!is_finite<n>(p)) throw Error("point.finite", "the point has a NaN or infinite coordinate");
      if (filter_ && filter_->visible_into(p, nullptr, seen)) {
        for (const ChartPolygon& poly : seen) {
          lifted.clear();
          for (const auto& v : poly) lifted.push_back(chart_.lift(midpoint(v)));
          f(lifted);
        }
        return;
      }
    }
    for (const auto& r : query_near(p).regions) f(r);
  }

 private:
  static std::array<double, n> midpoint(const ChartVertex& v) {
    std::array<double, n> t;
    for (std::size_t i = 0; i < n; ++i) t[i] = (v.iv[i].inf() + v.iv[i].sup()) / 2;
    return t;
  }

  void check_on_b(const Point<n>& p) const {
    if (!is_finite<n>(p)) throw Error("point.finite", "the point has a NaN or infinite coordinate");
    const Face<n>& B = s_.shaft.B;
    bool inside = in_hyperplane<K, n>(B, homogeneous<n>(p));
    for (const auto& f : B.boundary) {
      const Sign t = detail::in_plane_side<K, n>(f.points, homogeneous<n>(p), B.off_plane);
      inside = inside && (t == Sign::Zero || to_int(t) == f.orientation);
    }
    if (!inside)
      throw Error("point.not_on_face", "the point is not on face B, whose lines to A the structure holds");
  }

  // One walk down a piece's tree: the query point, the piece, and what to
  // do at pending leaves.
  struct Walk {
    const HVec<K, n>& P;
    int sigma_b;
    std::uint32_t piece;
    const Expand* expand;
  };

  // The direction d of H_O with sigma_b beta(d) < 0 (a point at infinity):
  // minus sigma_b times the part of beta's normal orthogonal to omega's,
  // |w|^2 b - (b . w) w, which is not zero since H_O is not parallel to
  // H_B (else O would lie in H_B or miss the wedge, and be culled).
  HVec<K, n> across_b(std::uint32_t occluder, int sigma_b) const {
    return K::template apply<n + 1>(
        [sigma_b](auto, const auto& w, const auto& b) {
          using T = std::decay_t<decltype(w[0])>;
          T ww(0), bw(0);
          for (std::size_t i = 0; i < n; ++i) {
            ww = ww + w[i] * w[i];
            bw = bw + b[i] * w[i];
          }
          std::array<T, n + 1> d;
          for (std::size_t i = 0; i < n; ++i)
            d[i] = sigma_b > 0 ? T(bw * w[i] - ww * b[i]) : T(ww * b[i] - bw * w[i]);
          d[n] = T(0);
          return d;
        },
        hyperplane_covector<K, n>(s_.occluders[occluder]), s_.shaft.hb);
  }

  // The side of h (a flat of `occluder`) that region r lies on, +1 or -1,
  // or 0 when h cuts it, with its parts in `cut`. Where h holds every line
  // of the region, the side is that of the moved point p' (class comment).
  int side(const LineVec<K, n>& h, std::uint32_t occluder, const Region& r, const Walk& w,
           std::optional<SplitResult<n, K>>& cut) const {
    ChartVec u = chart_.covector(through_point<K, n>(h, w.P));
    Sides sd = sides_of<K, n>(u, r.vertices());
    if (!sd.positive && !sd.negative) {
      u = chart_.covector(through_point<K, n>(h, across_b(occluder, w.sigma_b)));
      sd = sides_of<K, n>(u, r.vertices());
    }
    if (!sd.positive && !sd.negative) {
      u = chart_.covector(through_point<K, n>(h, *centroid_));
      sd = sides_of<K, n>(u, r.vertices());
    }
    if (!sd.negative) return 1;
    if (!sd.positive) return -1;
    cut = split(r, u);
    return 0;
  }

  void descend(std::uint32_t id, const Region& r, const Walk& w, std::vector<Region>& seen) const {
    const BspNode node = s_.nodes[id];  // a copy: expanding grows the nodes
    if (node.leaf()) {
      if (!s_.is_pending(id)) {
        if (node.label == Label::Visible) seen.push_back(r);
      } else if (w.expand) {
        (*w.expand)(id);
        descend(id, r, w, seen);
      } else {
        through_blockers(s_.pending[id], r, w, seen);
      }
      return;
    }
    const auto plane = static_cast<std::size_t>(node.plane);
    std::optional<SplitResult<n, K>> cut;
    const int t = side(s_.planes[plane], s_.sources[plane].occluder, r, w, cut);
    if (t > 0) return descend(node.pos, r, w, seen);
    if (t < 0) return descend(node.neg, r, w, seen);
    descend(node.pos, *cut->positive, w, seen);
    descend(node.neg, *cut->negative, w, seen);
  }

  // The part of region r (a pending leaf's) that blockers k on of the
  // piece leave visible: each blocker's two classes (blocker.hpp) are cut
  // off as the builder's insert_plain cuts them from a cell.
  void through_blockers(std::size_t k, const Region& r, const Walk& w, std::vector<Region>& seen) const {
    const auto& blockers = s_.blockers[w.piece];
    if (k == blockers.size()) return seen.push_back(r);
    std::optional<SplitResult<n, K>> cut;
    const int t = side(blockers[k].blocker.planes[0], blockers[k].occluder, r, w, cut);
    if (t >= 0) chain(k, 1, 1, t > 0 ? r : *cut->positive, w, seen);
    if (t <= 0) chain(k, 1, -1, t < 0 ? r : *cut->negative, w, seen);
  }

  // The part of r on side `sign` of blocker k's planes 0..j-1: its parts
  // off the side of plane j on are visible to blocker k.
  void chain(std::size_t k, std::size_t j, int sign, const Region& r, const Walk& w,
             std::vector<Region>& seen) const {
    const auto& a = s_.blockers[w.piece][k];
    if (j == a.blocker.planes.size()) return;  // inside every plane: blocked
    std::optional<SplitResult<n, K>> cut;
    const int t = side(a.blocker.planes[j], a.occluder, r, w, cut) * sign;
    if (t > 0) return chain(k, j + 1, sign, r, w, seen);
    if (t < 0) return through_blockers(k + 1, r, w, seen);
    const auto& kept = sign > 0 ? cut->positive : cut->negative;
    through_blockers(k + 1, *(sign > 0 ? cut->negative : cut->positive), w, seen);
    chain(k, j + 1, sign, *kept, w, seen);
  }

  auto filter_roots() const {
    std::vector<typename Filter::Root> out(roots_.size());
    for (std::size_t k = 0; k < roots_.size(); ++k) {
      const auto& piece = s_.shaft.pieces[k];
      typename Filter::Root& root = out[k];
      root.node = s_.roots[k];
      root.sigma_a = piece.sigma_a;
      for (std::size_t i : vertex_order(roots_[k])) root.corners.push_back(K::exact(roots_[k].vertex(i)));
      if (s_.shaft.cones_in_pair[piece.pair] > 1) root.cone = piece.cone.facets();
    }
    return out;
  }

  // The filter's polygons lifted to A, with their area in A's chart (the
  // shoelace formula on the same coordinates as volume()).
  VisibleRegion<n> from_filter(const std::vector<ChartPolygon>& polygons) const {
    VisibleRegion<n> out;
    for (const auto& poly : polygons) {
      std::vector<Point<n>> lifted;
      std::vector<std::array<double, n>> c;
      for (const auto& v : poly) {
        const std::array<double, n> t = midpoint(v);
        c.push_back(t);
        lifted.push_back(chart_.lift(t));
      }
      double twice = 0;
      for (std::size_t i = 0; i < c.size(); ++i) {
        const auto& a = c[i];
        const auto& b = c[(i + 1) % c.size()];
        twice += a[0] / a[2] * (b[1] / b[2]) - b[0] / b[2] * (a[1] / a[2]);
      }
      out.volume += std::fabs(twice) / 2;
      out.regions.push_back(std::move(lifted));
    }
    out.fraction = a_volume_ > 0 ? out.volume / a_volume_ : 0;
    return out;
  }

  // Vertex order: for n = 3 the cycle of the polygon's edges (renderers
  // want polygons in order), otherwise the cone's order.
  static std::vector<std::size_t> vertex_order(const Region& r) {
    std::vector<std::size_t> order;
    if constexpr (n == 3) {
      std::vector<std::array<std::size_t, 2>> adj(r.num_vertices(), {SIZE_MAX, SIZE_MAX});
      for (const Edge& e : r.edges())
        for (int k = 0; k < 2; ++k) (adj[e[k]][0] == SIZE_MAX ? adj[e[k]][0] : adj[e[k]][1]) = e[1 - k];
      std::size_t prev = SIZE_MAX, cur = 0;
      while (order.size() < r.num_vertices() && cur != SIZE_MAX) {
        order.push_back(cur);
        const std::size_t next = adj[cur][0] != prev ? adj[cur][0] : adj[cur][1];
        prev = cur;
        cur = next;
        if (cur == 0) break;
      }
      if (order.size() == r.num_vertices()) return order;
      order.clear();
    }
    for (std::size_t i = 0; i < r.num_vertices(); ++i) order.push_back(i);
    return order;
  }

  std::vector<Point<n>> lift(const Region& r) const {
    std::vector<Point<n>> out;
    for (std::size_t i : vertex_order(r)) out.push_back(chart_.lift(rounded<K, n>(r.vertex(i), canonical_)));
    return out;
  }

  double volume(const Region& r) const {
    std::vector<std::array<double, n - 1>> y;
    for (const auto& v : r.vertices()) {
      const auto c = rounded<K, n>(v, canonical_);
      std::array<double, n - 1> q;
      for (std::size_t i = 0; i + 1 < n; ++i) q[i] = c[i] / c[n - 1];
      y.push_back(q);
    }
    return polytope_volume<n, K>(r, y);
  }

  const VisibilityStructure<K, n>& s_;
  bool canonical_ = false;
  FaceChart<K, n> chart_;
  std::vector<Region> roots_;
  double a_volume_ = 0;
  std::optional<HVec<K, n>> centroid_;
  std::optional<Filter> filter_;
};

template <class K, std::size_t n>
VisibleRegion<n> visible_region(const VisibilityStructure<K, n>& s, const Point<n>& p,
                                bool canonical = false) {
  return RegionQuery<K, n>(s, canonical).query(p);
}

}  // namespace nvis
