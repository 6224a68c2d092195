#pragma once
// The Bajaj-Pascucci split of a cone by a hyperplane h (Bajaj and Pascucci,
// SoCG 1996; the paper's Sect. 5.1): classify the vertices by the sign of
// h . v, cut every edge whose ends have opposite signs, give each new vertex
// the facets common to the edge's ends plus h, and connect the vertices lying
// on h by the combinatorial adjacency test. The work grows with the vertices
// and edges stored, never with the full face lattice.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "nvis/kernels/sign.hpp"
#include "nvis/kernels/support.hpp"
#include "nvis/polytope/cone.hpp"

namespace nvis {

template <std::size_t D, class K>
struct SplitResult {
  std::optional<Cone<D, K>> positive, negative;
};

namespace detail {

// One part of the split: the closed side where sign(h . v) is `side` or 0.
template <std::size_t D, class K>
struct SplitPart {
  using Vec = typename K::template Vec<D>;
  const Cone<D, K>& cone;
  const std::vector<Sign>& sign;
  const std::vector<Vec>& cut_vertex;   // one per cut edge
  const std::vector<IndexSet>& cut_on;  // facets of P the cut vertex lies on
  const std::vector<Edge>& cut_edge;    // the edge it cuts
  Sign side;

  std::optional<Cone<D, K>> build(const Vec& h) const {
    std::vector<std::uint32_t> vmap(cone.num_vertices(), UINT32_MAX);
    std::vector<Vec> vertices;
    std::vector<const IndexSet*> old_on;  // not copied: the part's own sets are built in assemble
    bool strict = false;
    for (std::size_t v = 0; v < cone.num_vertices(); ++v) {
      if (sign[v] != side && sign[v] != Sign::Zero) continue;
      strict = strict || sign[v] == side;
      vmap[v] = static_cast<std::uint32_t>(vertices.size());
      vertices.push_back(cone.vertex(v));
      old_on.push_back(&cone.facets_of(v));
    }
    if (!strict) return std::nullopt;  // empty or lower-dimensional
    std::vector<std::uint32_t> on_h;
    for (std::size_t v = 0; v < cone.num_vertices(); ++v)
      if (vmap[v] != UINT32_MAX && sign[v] == Sign::Zero) on_h.push_back(vmap[v]);
    std::vector<Edge> edges;
    for (const Edge& e : cone.edges()) {
      const std::uint32_t a = vmap[e[0]], b = vmap[e[1]];
      if (a != UINT32_MAX && b != UINT32_MAX && (sign[e[0]] == side || sign[e[1]] == side))
        edges.push_back({a, b});
    }
    for (std::size_t c = 0; c < cut_vertex.size(); ++c) {
      const std::uint32_t id = static_cast<std::uint32_t>(vertices.size());
      vertices.push_back(cut_vertex[c]);
      old_on.push_back(&cut_on[c]);
      on_h.push_back(id);
      const std::uint32_t kept = sign[cut_edge[c][0]] == side ? cut_edge[c][0] : cut_edge[c][1];
      edges.push_back({vmap[kept], id});
    }
    return assemble(h, std::move(vertices), old_on, on_h, std::move(edges));
  }

  // Facets of the part: the old facets that keep a vertex strictly on this
  // side (the others meet the part only inside h), then h itself, oriented
  // inward.
  std::optional<Cone<D, K>> assemble(const Vec& h, std::vector<Vec> vertices,
                                     const std::vector<const IndexSet*>& old_on,
                                     const std::vector<std::uint32_t>& on_h, std::vector<Edge> edges) const {
    const std::size_t nv = vertices.size();
    std::vector<bool> strictly(nv, true);
    for (std::uint32_t v : on_h) strictly[v] = false;
    std::vector<bool> keep(cone.num_facets(), false);
    for (std::size_t v = 0; v < nv; ++v)
      if (strictly[v]) old_on[v]->for_each([&](std::size_t f) { keep[f] = true; });
    std::vector<std::uint32_t> fmap(cone.num_facets(), UINT32_MAX);
    std::vector<Vec> facets;
    for (std::size_t f = 0; f < cone.num_facets(); ++f)
      if (keep[f]) {
        fmap[f] = static_cast<std::uint32_t>(facets.size());
        facets.push_back(cone.facet(f));
      }
    const std::size_t hf = facets.size();
    facets.push_back(side == Sign::Positive ? h : K::negate(h));
    std::vector<IndexSet> on(nv, IndexSet(facets.size()));
    for (std::size_t v = 0; v < nv; ++v)
      old_on[v]->for_each([&](std::size_t f) {
        if (fmap[f] != UINT32_MAX) on[v].insert(fmap[f]);
      });
    for (std::uint32_t v : on_h) on[v].insert(hf);
    const auto in_h = combinatorial_edges(on, on_h, D >= 2 ? D - 2 : 0);
    edges.insert(edges.end(), in_h.begin(), in_h.end());
    return Cone<D, K>(std::move(vertices), std::move(facets), std::move(on), std::move(edges));
  }
};

// The supports of the cut vertices (support.hpp): each lies on h and on the
// facets common to its edge's ends, and strictly inside every other facet
// of the cone (a facet holding a positive combination of two points of the
// cone holds both); the first of those is its witness.
template <std::size_t D, class K>
std::shared_ptr<const SupportTable<D>> support_table(const Cone<D, K>& cone, const typename K::template Vec<D>& h,
                                                     const std::vector<IndexSet>& cut_on) {
  auto t = std::make_shared<SupportTable<D>>();
  t->planes.reserve(cone.num_facets() + 1);
  for (const auto& f : cone.facets()) t->planes.push_back(K::template enclosure<D>(f));
  const auto hi = static_cast<std::uint32_t>(cone.num_facets());
  t->planes.push_back(K::template enclosure<D>(h));
  t->start.reserve(cut_on.size() + 1);
  t->witness.reserve(cut_on.size());
  for (const IndexSet& on : cut_on) {
    t->start.push_back(static_cast<std::uint32_t>(t->on.size()));
    t->on.push_back(hi);  // h first: the common facets alone have rank D - 2
    on.for_each([&](std::size_t f) { t->on.push_back(static_cast<std::uint32_t>(f)); });
    std::uint32_t w = 0;
    while (w < hi && on.contains(w)) ++w;  // w < hi for every valid cone
    t->witness.push_back(w);
  }
  t->start.push_back(static_cast<std::uint32_t>(t->on.size()));
  return t;
}

}  // namespace detail

template <std::size_t D, class K>
SplitResult<D, K> split(const Cone<D, K>& cone, const typename K::template Vec<D>& h) {
  using Vec = typename K::template Vec<D>;
  std::vector<Sign> sign(cone.num_vertices());
  K::template sign_dots<D>(h, cone.vertices(), sign);
  bool pos = false, neg = false;
  for (const Sign s : sign) {
    pos = pos || s == Sign::Positive;
    neg = neg || s == Sign::Negative;
  }
  // A hyperplane that leaves every vertex on one closed side cuts nothing:
  // it meets the cone at most in a proper face, which is not a new facet.
  if (!pos || !neg) {
    SplitResult<D, K> whole;
    (pos ? whole.positive : whole.negative) = cone;
    if (!pos && !neg) whole = {};
    return whole;
  }
  std::vector<Vec> cut_vertex;
  std::vector<IndexSet> cut_on;
  std::vector<Edge> cut_edge;
  for (const Edge& e : cone.edges()) {
    const Sign a = sign[e[0]], b = sign[e[1]];
    if (a == Sign::Zero || b == Sign::Zero || a == b) continue;
    cut_on.push_back(cone.facets_of(e[0]) & cone.facets_of(e[1]));
    cut_edge.push_back(a == Sign::Positive ? e : Edge{e[1], e[0]});
  }
  std::shared_ptr<const SupportTable<D>> table;
  if constexpr (uses_support<K>) table = detail::support_table<D, K>(cone, h, cut_on);
  cut_vertex.reserve(cut_edge.size());
  for (std::size_t c = 0; c < cut_edge.size(); ++c) {
    const Vec &p = cone.vertex(cut_edge[c][0]), &q = cone.vertex(cut_edge[c][1]);
    if constexpr (uses_support<K>)
      cut_vertex.push_back(K::template combine<D>(h, p, q, Support<D>{table, static_cast<std::uint32_t>(c)}));
    else
      cut_vertex.push_back(K::combine(h, p, q));
  }
  SplitResult<D, K> out;
  out.positive = detail::SplitPart<D, K>{cone, sign, cut_vertex, cut_on, cut_edge, Sign::Positive}.build(h);
  out.negative = detail::SplitPart<D, K>{cone, sign, cut_vertex, cut_on, cut_edge, Sign::Negative}.build(h);
  return out;
}

}  // namespace nvis
