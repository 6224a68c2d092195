#pragma once
// The Bajaj-Pascucci split of a cone by a hyperplane h (Bajaj and Pascucci,
// SoCG 1996; the paper's Sect. 5.1): classify the vertices by the sign of
// h . v, cut every edge whose ends have opposite signs, give each new vertex
// the facets common to the edge's ends plus h, and connect the vertices lying
// on h by the combinatorial adjacency test. The work grows with the vertices
// and edges stored, never with the full face lattice.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "nvis/kernels/sign.hpp"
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

}  // namespace detail

template <std::size_t D, class K>
SplitResult<D, K> split(const Cone<D, K>& cone, const typename K::template Vec<D>& h) {
  using Vec = typename K::template Vec<D>;
  std::vector<Sign> sign(cone.num_vertices());
  bool pos = false, neg = false;
  for (std::size_t v = 0; v < cone.num_vertices(); ++v) {
    sign[v] = K::sign_dot(h, cone.vertex(v));
    pos = pos || sign[v] == Sign::Positive;
    neg = neg || sign[v] == Sign::Negative;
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
    const std::uint32_t p = a == Sign::Positive ? e[0] : e[1], q = a == Sign::Positive ? e[1] : e[0];
    cut_vertex.push_back(K::combine(h, cone.vertex(p), cone.vertex(q)));
    cut_on.push_back(cone.facets_of(p) & cone.facets_of(q));
    cut_edge.push_back(e);
  }
  SplitResult<D, K> out;
  out.positive = detail::SplitPart<D, K>{cone, sign, cut_vertex, cut_on, cut_edge, Sign::Positive}.build(h);
  out.negative = detail::SplitPart<D, K>{cone, sign, cut_vertex, cut_on, cut_edge, Sign::Negative}.build(h);
  return out;
}

}  // namespace nvis
