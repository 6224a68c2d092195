#pragma once
// The face lattice of a cone, derived on request from its vertex-facet
// incidences: every proper face is the set of vertices on some facets, and
// the faces covered by a face G are the inclusion-maximal sets G & V(f) over
// the facets f not containing G. Faces are kept as vertex sets, level by level
// from the facets down to the vertices.
#include <algorithm>
#include <cstddef>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "nvis/kernels/budget.hpp"
#include "nvis/polytope/cone.hpp"
#include "nvis/polytope/index_set.hpp"

namespace nvis {

struct FaceLattice {
  // levels[0] = facets, ..., levels.back() = vertices (as vertex sets).
  std::vector<std::vector<IndexSet>> levels;
  // below[k][i]: indices into levels[k+1] of the faces covered by levels[k][i].
  std::vector<std::vector<std::vector<std::size_t>>> below;

  // Face counts by dimension of the projective polytope, vertices first.
  std::vector<std::size_t> f_vector() const {
    std::vector<std::size_t> f;
    for (auto it = levels.rbegin(); it != levels.rend(); ++it) f.push_back(it->size());
    return f;
  }
};

namespace detail {

inline std::vector<IndexSet> maximal_subsets(std::vector<IndexSet> c) {
  std::sort(c.begin(), c.end(), [](const IndexSet& a, const IndexSet& b) { return a.count() > b.count(); });
  std::vector<IndexSet> out;
  for (auto& s : c) {
    bool covered = false;
    for (const auto& o : out) covered = covered || s.subset_of(o);
    if (!covered) out.push_back(std::move(s));
  }
  return out;
}

}  // namespace detail

template <std::size_t D, class K>
std::vector<IndexSet> facet_vertex_sets(const Cone<D, K>& c) {
  std::vector<IndexSet> v(c.num_facets(), IndexSet(c.num_vertices()));
  for (std::size_t i = 0; i < c.num_vertices(); ++i) c.facets_of(i).for_each([&](std::size_t f) { v[f].insert(i); });
  return v;
}

// Stops after D-1 levels (a (D-1)-polytope has faces of dimensions 0..D-2),
// so inconsistent incidences from an unsound kernel cannot make it loop.
template <std::size_t D, class K>
FaceLattice face_lattice(const Cone<D, K>& c) {
  const auto facets = facet_vertex_sets(c);
  FaceLattice l;
  l.levels.push_back(facets);
  while (l.levels.size() < D - 1) {
    const auto& top = l.levels.back();
    std::vector<IndexSet> next;
    std::unordered_map<IndexSet, std::size_t, IndexSetHash> index;
    std::vector<std::vector<std::size_t>> below(top.size());
    for (std::size_t g = 0; g < top.size(); ++g) {
      charge_budget(facets.size());  // budget.hpp: a level can take minutes
      std::unordered_set<IndexSet, IndexSetHash> cand;
      for (const auto& f : facets) {
        IndexSet s = top[g] & f;
        if (s.count() > 0 && !(s == top[g])) cand.insert(std::move(s));
      }
      for (auto& s : detail::maximal_subsets(std::vector<IndexSet>(cand.begin(), cand.end()))) {
        auto [it, fresh] = index.emplace(s, next.size());
        if (fresh) next.push_back(std::move(s));
        below[g].push_back(it->second);
      }
    }
    l.below.push_back(std::move(below));
    l.levels.push_back(std::move(next));
  }
  return l;
}

template <std::size_t D, class K>
std::vector<std::size_t> f_vector(const Cone<D, K>& c) {
  return face_lattice(c).f_vector();
}

}  // namespace nvis
