#pragma once
// The validator of tests and of the fuzz harness: a cone's stored data must
// be exactly consistent. Every facet's vertices lie exactly on its hyperplane
// and all others strictly inside; every vertex lies on at least D-1 facets
// and every facet holds at least D-1 vertices; the edges are exactly the
// pairs the combinatorial adjacency test accepts; and, when the lattice is
// derived, Euler-Poincare and the diamond property hold. With an unsound
// kernel (Double) the report lists what broke, which the stability
// benchmarks count.
#include <algorithm>
#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include "nvis/polytope/cone.hpp"
#include "nvis/polytope/lattice.hpp"

namespace nvis {

struct ValidationReport {
  std::vector<std::string> problems;
  std::vector<std::size_t> f_vector;  // when the lattice was derived
  bool ok() const { return problems.empty(); }
};

namespace detail {

template <std::size_t D, class K>
void check_incidences(const Cone<D, K>& c, ValidationReport& r) {
  std::vector<std::size_t> per_facet(c.num_facets(), 0);
  for (std::size_t v = 0; v < c.num_vertices(); ++v) {
    for (std::size_t f = 0; f < c.num_facets(); ++f) {
      const Sign s = K::sign_dot(c.facet(f), c.vertex(v));
      const bool on = c.incident(v, f);
      if (on && s != Sign::Zero)
        r.problems.push_back("vertex " + std::to_string(v) + " is not on facet " + std::to_string(f));
      if (!on && s != Sign::Positive)
        r.problems.push_back("vertex " + std::to_string(v) + " is not strictly inside facet " +
                             std::to_string(f));
      per_facet[f] += on;
    }
    if (c.facets_of(v).count() < D - 1)
      r.problems.push_back("vertex " + std::to_string(v) + " lies on fewer than D-1 facets");
  }
  for (std::size_t f = 0; f < c.num_facets(); ++f)
    if (per_facet[f] < D - 1)
      r.problems.push_back("facet " + std::to_string(f) + " has fewer than D-1 vertices");
}

// Reports unless the cone's edges are `expect` (as sets of unordered pairs).
template <std::size_t D, class K>
void compare_edges(const Cone<D, K>& c, std::vector<Edge> expect, const std::string& what,
                   ValidationReport& r) {
  auto have = c.edges();
  for (auto* list : {&have, &expect}) {
    for (auto& e : *list)
      if (e[0] > e[1]) std::swap(e[0], e[1]);
    std::sort(list->begin(), list->end());
  }
  if (expect != have)
    r.problems.push_back("edges (" + std::to_string(have.size()) + ") differ from " + what + " (" +
                         std::to_string(expect.size()) + ")");
}

template <std::size_t D, class K>
void check_edges(const Cone<D, K>& c, ValidationReport& r) {
  std::vector<std::uint32_t> all(c.num_vertices());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<std::uint32_t>(i);
  compare_edges(c, combinatorial_edges(c.incidence(), all, D - 2), "the adjacency test's", r);
}

inline void check_lattice(const FaceLattice& l, std::size_t d, ValidationReport& r) {
  r.f_vector = l.f_vector();
  long euler = 0;
  for (std::size_t i = 0; i < r.f_vector.size(); ++i)
    euler += (i % 2 ? -1 : 1) * static_cast<long>(r.f_vector[i]);
  if (euler != 1 - (d % 2 ? -1 : 1))
    r.problems.push_back("Euler-Poincare fails: alternating sum " + std::to_string(euler));
  for (const auto& v : l.levels.back())
    if (v.count() != 1) r.problems.push_back("a minimal face is not a single vertex");
  if (l.levels.size() >= 2)
    for (const auto& e : l.levels[l.levels.size() - 2])
      if (e.count() != 2) r.problems.push_back("an edge does not have exactly two vertices");
  for (std::size_t k = 0; k + 1 < l.below.size(); ++k)
    for (const auto& children : l.below[k]) {
      std::map<std::size_t, int> seen;
      for (std::size_t c : children)
        for (std::size_t g : l.below[k + 1][c]) ++seen[g];
      for (const auto& [g, m] : seen)
        if (m != 2) r.problems.push_back("diamond property fails at level " + std::to_string(k));
    }
  if (!l.levels.empty() && l.levels.size() >= 2) {
    std::vector<int> ridges(l.levels[1].size(), 0);
    for (const auto& children : l.below[0])
      for (std::size_t c : children) ++ridges[c];
    for (int m : ridges)
      if (m != 2) r.problems.push_back("a ridge is not in exactly two facets");
  }
}

// The edges (stored or derived) are the lattice's 1-faces, which face
// enumeration finds from the incidences by another route.
template <std::size_t D, class K>
void check_lattice_edges(const Cone<D, K>& c, const FaceLattice& l, ValidationReport& r) {
  if (l.levels.size() < 2) return;
  std::vector<Edge> from_lattice;
  for (const auto& e : l.levels[l.levels.size() - 2]) {
    std::vector<std::uint32_t> ends;
    e.for_each([&](std::size_t v) { ends.push_back(static_cast<std::uint32_t>(v)); });
    if (ends.size() == 2) from_lattice.push_back({ends[0], ends[1]});
  }
  compare_edges(c, std::move(from_lattice), "the face lattice's", r);
}

}  // namespace detail

template <std::size_t D, class K>
ValidationReport validate(const Cone<D, K>& c, bool lattice = false) {
  ValidationReport r;
  detail::check_incidences(c, r);
  detail::check_edges(c, r);
  if (lattice && r.ok()) {
    const FaceLattice l = face_lattice(c);
    detail::check_lattice(l, D - 1, r);
    detail::check_lattice_edges(c, l, r);
  }
  return r;
}

}  // namespace nvis
