#pragma once
// The Bajaj-Pascucci split of a cone by a hyperplane h (Bajaj and Pascucci,
// SoCG 1996; the paper's Sect. 5.1): classify the vertices by the sign of
// h . v, cut every edge whose ends have opposite signs, give each new vertex
// the facets common to the edge's ends plus h. The work grows with the
// vertices, incidences and edges stored, never with the full face lattice.
//
// The parts' edges are not derived (Cone::edges() does it on request) except
// in D = 3, where they are free: the old ones, one per cut, and the segment
// P n h between the two vertices on h. For D >= 4 the edges inside h cost a
// pair test over the vertices on h, for both parts, while a later split of a
// part needs only its edges that cross the new hyperplane: when the cone
// does not store its edges they are the pairs of a positive and a negative
// vertex that the combinatorial adjacency test accepts (the double
// description step). At n = 5 the pair test inside h was 87 % of a split,
// and most cells of a BSP are never split again (docs/polytopes.md).
//
// Every buffer is sized before it is filled: at n = 2 a split moves a few
// vertices, and allocations were half of its time.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "nvis/kernels/budget.hpp"
#include "nvis/kernels/sign.hpp"
#include "nvis/kernels/support.hpp"
#include "nvis/polytope/adjacency.hpp"
#include "nvis/polytope/cone.hpp"

namespace nvis {

template <std::size_t D, class K>
struct SplitResult {
  std::optional<Cone<D, K>> positive, negative;
};

namespace detail {

// The facets of P a vertex of a part lies on: those of an old vertex
// (a == b), or those common to the ends of the edge a cut vertex cuts.
struct Origin {
  const IndexSet* a;
  const IndexSet* b;
};

// One part of the split: the closed side where sign(h . v) is `side` or 0.
template <std::size_t D, class K>
struct SplitPart {
  using Vec = typename K::template Vec<D>;
  const Cone<D, K>& cone;
  const std::vector<Sign>& sign;
  const std::vector<Vec>& cut_vertex;  // one per cut edge
  const std::vector<Edge>& cut_edge;   // the edge it cuts: positive end, negative end
  Sign side;

  bool in_part(std::size_t v) const { return sign[v] == side || sign[v] == Sign::Zero; }

  std::optional<Cone<D, K>> build(const Vec& h) const {
    const std::size_t n = cone.num_vertices(), cuts = cut_vertex.size();
    std::size_t kept = 0, zeros = 0;
    for (std::size_t v = 0; v < n; ++v) {
      kept += in_part(v) ? 1 : 0;
      zeros += sign[v] == Sign::Zero ? 1 : 0;
    }
    if (kept == zeros) return std::nullopt;  // empty or lower-dimensional
    std::vector<std::uint32_t> vmap(n, UINT32_MAX);
    std::vector<Vec> vertices;
    std::vector<Origin> origin;
    std::vector<std::uint32_t> on_h;
    vertices.reserve(kept + cuts);
    origin.reserve(kept + cuts);
    on_h.reserve(zeros + cuts);
    for (std::size_t v = 0; v < n; ++v) {
      if (!in_part(v)) continue;
      vmap[v] = static_cast<std::uint32_t>(vertices.size());
      if (sign[v] == Sign::Zero) on_h.push_back(vmap[v]);
      vertices.push_back(cone.vertex(v));
      origin.push_back({&cone.facets_of(v), &cone.facets_of(v)});
    }
    const bool keep_edges = D == 3 && cone.has_edges();
    std::vector<Edge> edges;
    if (keep_edges) {
      edges.reserve(cone.stored_edges().size() + cuts + 1);
      for (const Edge& e : cone.stored_edges()) {
        const std::uint32_t a = vmap[e[0]], b = vmap[e[1]];
        if (a != UINT32_MAX && b != UINT32_MAX && (sign[e[0]] == side || sign[e[1]] == side))
          edges.push_back({a, b});
      }
    }
    for (std::size_t c = 0; c < cuts; ++c) {
      const auto id = static_cast<std::uint32_t>(vertices.size());
      const Edge& e = cut_edge[c];
      vertices.push_back(cut_vertex[c]);
      origin.push_back({&cone.facets_of(e[0]), &cone.facets_of(e[1])});
      on_h.push_back(id);
      if (keep_edges) edges.push_back({vmap[sign[e[0]] == side ? e[0] : e[1]], id});
    }
    // A proper split in D = 3 leaves P n h a 2-D cone: two vertices on h.
    if (keep_edges && on_h.size() == 2) {
      edges.push_back({on_h[0], on_h[1]});
      return assemble(h, std::move(vertices), origin, on_h, std::move(edges));
    }
    return assemble(h, std::move(vertices), origin, on_h, std::nullopt);
  }

  // The old facets that keep a vertex strictly on this side (the others
  // meet the part only inside h), numbered in order; UINT32_MAX for the rest.
  std::vector<std::uint32_t> kept_facets(std::size_t& count) const {
    std::vector<std::uint32_t> fmap(cone.num_facets(), UINT32_MAX);
    for (std::size_t v = 0; v < cone.num_vertices(); ++v)
      if (sign[v] == side) cone.facets_of(v).for_each([&](std::size_t f) { fmap[f] = 0; });
    count = 0;
    for (auto& f : fmap)
      if (f != UINT32_MAX) f = static_cast<std::uint32_t>(count++);
    return fmap;
  }

  // Facets of the part: the kept old facets, then h itself, oriented inward.
  std::optional<Cone<D, K>> assemble(const Vec& h, std::vector<Vec> vertices,
                                     const std::vector<Origin>& origin,
                                     const std::vector<std::uint32_t>& on_h,
                                     std::optional<std::vector<Edge>> edges) const {
    std::size_t hf = 0;
    const std::vector<std::uint32_t> fmap = kept_facets(hf);
    std::vector<Vec> facets;
    facets.reserve(hf + 1);
    for (std::size_t f = 0; f < cone.num_facets(); ++f)
      if (fmap[f] != UINT32_MAX) facets.push_back(cone.facet(f));
    facets.push_back(side == Sign::Positive ? h : K::negate(h));
    std::vector<IndexSet> on;
    on.reserve(vertices.size());
    // With every old facet kept the numbering is unchanged: a word-wise AND
    // (a per-bit renumbering was a fifth of the n = 5 split).
    const bool all_kept = hf == cone.num_facets();
    for (std::size_t v = 0; v < vertices.size(); ++v) {
      if (all_kept) {
        on.push_back(*origin[v].a & *origin[v].b);
        continue;
      }
      on.emplace_back(facets.size());
      for_each_in_both(*origin[v].a, *origin[v].b, [&](std::size_t f) {
        if (fmap[f] != UINT32_MAX) on[v].insert(fmap[f]);
      });
    }
    for (std::uint32_t v : on_h) on[v].insert(hf);
    if (!edges) return Cone<D, K>(std::move(vertices), std::move(facets), std::move(on));
    return Cone<D, K>(std::move(vertices), std::move(facets), std::move(on), std::move(*edges));
  }
};

// The edges from a positive to a negative vertex, positive end first: the
// stored edges that cross h, or the pairs the adjacency test accepts.
template <std::size_t D, class K>
std::vector<Edge> crossing_edges(const Cone<D, K>& cone, const std::vector<Sign>& sign) {
  std::vector<Edge> out;
  if (cone.has_edges()) {
    std::size_t cuts = 0;
    for (const Edge& e : cone.stored_edges())
      cuts += sign[e[0]] != Sign::Zero && sign[e[1]] != Sign::Zero && sign[e[0]] != sign[e[1]] ? 1 : 0;
    out.reserve(cuts);
    for (const Edge& e : cone.stored_edges()) {
      const Sign a = sign[e[0]], b = sign[e[1]];
      if (a == Sign::Zero || b == Sign::Zero || a == b) continue;
      out.push_back(a == Sign::Positive ? e : Edge{e[1], e[0]});
    }
    return out;
  }
  std::vector<std::uint32_t> all(cone.num_vertices());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<std::uint32_t>(i);
  AdjacencyTest test(cone.incidence(), all, cone.num_facets(), D - 2);
  std::vector<std::uint64_t> pos(test.rays_words(), 0), neg(test.rays_words(), 0);
  for (std::size_t v = 0; v < sign.size(); ++v) {
    if (sign[v] == Sign::Positive) pos[v / 64] |= std::uint64_t{1} << (v % 64);
    if (sign[v] == Sign::Negative) neg[v / 64] |= std::uint64_t{1} << (v % 64);
  }
  test.for_each_adjacent_across(pos, neg, [&](std::size_t a, std::size_t b) {
    out.push_back({static_cast<std::uint32_t>(a), static_cast<std::uint32_t>(b)});
  });
  return out;
}

// The supports of the cut vertices (support.hpp): each lies on h and on the
// facets common to its edge's ends, and strictly inside every other facet
// of the cone (a facet holding a positive combination of two points of the
// cone holds both); the first of those is its witness. Row c of the table
// is cut vertex c's.
template <std::size_t D, class K>
std::shared_ptr<const SupportTable<D>> support_table(const Cone<D, K>& cone,
                                                     const typename K::template Vec<D>& h,
                                                     const std::vector<Edge>& cut_edge) {
  auto t = std::make_shared<SupportTable<D>>();
  t->planes.reserve(cone.num_facets() + 1);
  for (const auto& f : cone.facets()) t->planes.push_back(K::template enclosure<D>(f));
  const auto hi = static_cast<std::uint32_t>(cone.num_facets());
  t->planes.push_back(K::template enclosure<D>(h));
  t->first = hi;
  t->words = (cone.num_facets() + 64) / 64;
  t->witness.resize(cut_edge.size());
  t->on.assign(cut_edge.size() * t->words, 0);
  for (std::size_t c = 0; c < cut_edge.size(); ++c) {
    const IndexSet &a = cone.facets_of(cut_edge[c][0]), &b = cone.facets_of(cut_edge[c][1]);
    std::uint32_t w = 0;
    while (w < hi && a.contains(w) && b.contains(w)) ++w;  // w < hi for every valid cone
    t->witness[c] = w;
    std::uint64_t* row = t->on.data() + c * t->words;
    for (std::size_t k = 0; k < std::min({a.words(), b.words(), t->words}); ++k)
      row[k] = a.word(k) & b.word(k);
  }
  return t;
}

// The new vertex of every cut edge; all at once, told their supports,
// when the kernel uses supports.
template <std::size_t D, class K>
std::vector<typename K::template Vec<D>> cut_vertices(const Cone<D, K>& cone,
                                                      const typename K::template Vec<D>& h,
                                                      const std::vector<Edge>& cut_edge) {
  if constexpr (uses_support<K>) {
    using Vec = typename K::template Vec<D>;
    const auto ends = [&](std::size_t c) {
      return std::pair<const Vec&, const Vec&>(cone.vertex(cut_edge[c][0]), cone.vertex(cut_edge[c][1]));
    };
    return K::template combine_all<D>(h, cut_edge.size(), ends, support_table<D, K>(cone, h, cut_edge));
  } else {
    std::vector<typename K::template Vec<D>> out;
    out.reserve(cut_edge.size());
    for (const Edge& e : cut_edge) out.push_back(K::combine(h, cone.vertex(e[0]), cone.vertex(e[1])));
    return out;
  }
}

}  // namespace detail

template <std::size_t D, class K>
SplitResult<D, K> split(const Cone<D, K>& cone, const typename K::template Vec<D>& h) {
  charge_budget(cone.num_vertices());  // budget.hpp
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
  const std::vector<Edge> cut_edge = detail::crossing_edges(cone, sign);
  const auto cut_vertex = detail::cut_vertices<D, K>(cone, h, cut_edge);
  SplitResult<D, K> out;
  out.positive = detail::SplitPart<D, K>{cone, sign, cut_vertex, cut_edge, Sign::Positive}.build(h);
  out.negative = detail::SplitPart<D, K>{cone, sign, cut_vertex, cut_edge, Sign::Negative}.build(h);
  return out;
}

}  // namespace nvis
