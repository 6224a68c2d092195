#pragma once
// The face lattice of a cone, derived on request from its vertex-facet
// incidences: every proper face is the set of vertices on some facets, and
// the faces covered by a face G are the inclusion-maximal sets G & V(f) over
// the facets f not containing G. Faces are kept as vertex sets, level by level
// from the facets down to the vertices.
//
// Two routes. face_lattice() applies that definition to whatever incidences
// it is given, so that the validator can judge a cone it does not trust (a
// floating kernel's, or a kernel under test); its cost is faces x facets.
// f_vector() counts the faces of a polytope's lattice in time that grows with
// the faces and their incidences (face_count.hpp): 0.1 s instead of 4 s for
// the n = 5 minimal polytope of two standard 4-simplices, 0.4 s for two
// random ones (5.6 million faces, 16,000 facets), where the definition had
// not finished after 10 minutes (docs/polytopes.md, "Face lattice").
#include <algorithm>
#include <cstddef>
#include <unordered_map>
#include <vector>

#include "nvis/kernels/budget.hpp"
#include "nvis/polytope/cone.hpp"
#include "nvis/polytope/face_count.hpp"
#include "nvis/polytope/fixed_bits.hpp"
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

template <std::size_t D, class K>
std::vector<IndexSet> facet_vertex_sets(const Cone<D, K>& c) {
  std::vector<IndexSet> v(c.num_facets(), IndexSet(c.num_vertices()));
  for (std::size_t i = 0; i < c.num_vertices(); ++i)
    c.facets_of(i).for_each([&](std::size_t f) { v[f].insert(i); });
  return v;
}

namespace detail {

// The inclusion-maximal sets of c, by pairwise inclusion from the largest
// down (the pulling triangulation's faces of a face, volume.hpp).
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

// The facets on every vertex of g (all of them for the empty set).
inline IndexSet facets_on(const IndexSet& g, const std::vector<IndexSet>& incidence, std::size_t num_facets) {
  IndexSet on;
  bool first = true;
  g.for_each([&](std::size_t v) {
    on = first ? incidence[v] : on & incidence[v];
    first = false;
  });
  if (first)
    for (std::size_t f = 0; f < num_facets; ++f) on.insert(f);
  return on;
}

// The faces covered by g: the maximal candidates X = g & V(f) over the facets
// f not containing g. Each distinct candidate is tested once, by Kaibel and
// Pfetsch's criterion (2002): X is maximal iff every facet that contains X
// but not g meets g in X itself, i.e. in no more than |X| vertices; those
// facets give X again and are not tested twice.
inline std::vector<IndexSet> covered_faces(const IndexSet& g, const std::vector<IndexSet>& facets,
                                           const std::vector<IndexSet>& incidence) {
  const std::size_t m = facets.size();
  const IndexSet on_g = facets_on(g, incidence, m);
  std::vector<IndexSet> meet(m);
  std::vector<std::size_t> size(m, 0);
  std::vector<bool> done(m, false);
  for (std::size_t f = 0; f < m; ++f) {
    if (on_g.contains(f)) continue;
    meet[f] = g & facets[f];
    size[f] = meet[f].count();
  }
  std::vector<IndexSet> out;
  for (std::size_t f = 0; f < m; ++f) {
    if (done[f] || size[f] == 0) continue;
    bool maximal = true;
    facets_on(meet[f], incidence, m).for_each([&](std::size_t o) {
      if (on_g.contains(o)) return;
      if (size[o] > size[f]) maximal = false;
      if (size[o] == size[f]) done[o] = true;
    });
    if (maximal) out.push_back(meet[f]);
  }
  return out;
}

// The facets' vertex sets as fixed-width sets, for the face count.
template <std::size_t W, std::size_t D, class K>
std::vector<FixedBits<W>> fixed_facet_sets(const Cone<D, K>& c) {
  std::vector<FixedBits<W>> v(c.num_facets());
  for (std::size_t i = 0; i < c.num_vertices(); ++i)
    c.facets_of(i).for_each([&](std::size_t f) { v[f].insert(i); });
  return v;
}

}  // namespace detail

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
      charge_budget(facets.size());  // budget.hpp: covered_faces scans every facet
      for (auto& s : detail::covered_faces(top[g], facets, c.incidence())) {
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

// The f-vector of the cone's polytope, vertices first, by the face count for
// up to 512 vertices (face_count.hpp), else from the lattice. The count
// assumes the incidences are a polytope's, as a certified kernel's are.
template <std::size_t D, class K>
std::vector<std::size_t> f_vector(const Cone<D, K>& c) {
  const std::size_t words = (c.num_vertices() + 63) / 64, levels = D - 1;
  if (words <= 1) return detail::count_faces(detail::fixed_facet_sets<1>(c), levels);
  if (words <= 2) return detail::count_faces(detail::fixed_facet_sets<2>(c), levels);
  if (words <= 4) return detail::count_faces(detail::fixed_facet_sets<4>(c), levels);
  if (words <= 8) return detail::count_faces(detail::fixed_facet_sets<8>(c), levels);
  return face_lattice(c).f_vector();
}

}  // namespace nvis
