#pragma once
// The d-volume of a convex d-polytope given as a cone of R^(d+1) (vertices
// with positive last coordinate) and its vertex-facet incidences, in
// doubles: a pulling triangulation (every face is the cone from its first
// vertex over its facets not containing that vertex; the facets of a face S
// are the maximal proper sets S & V(F) over the polytope's facets F). Used
// for reporting volumes and fractions, which are doubles by the protocol;
// no decision depends on it.
#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

#include "nvis/polytope/cone.hpp"
#include "nvis/polytope/lattice.hpp"

namespace nvis {

namespace detail {

template <std::size_t d>
double simplex_det(const std::vector<std::array<double, d>>& y, const std::vector<std::size_t>& chain) {
  std::array<std::array<double, d>, d> m;
  for (std::size_t i = 0; i < d; ++i)
    for (std::size_t j = 0; j < d; ++j) m[i][j] = y[chain[i + 1]][j] - y[chain[0]][j];
  double det = 1;
  for (std::size_t c = 0; c < d; ++c) {  // Gaussian elimination, partial pivoting
    std::size_t piv = c;
    for (std::size_t r = c + 1; r < d; ++r)
      if (std::fabs(m[r][c]) > std::fabs(m[piv][c])) piv = r;
    if (m[piv][c] == 0) return 0;
    if (piv != c) std::swap(m[piv], m[c]), det = -det;
    det *= m[c][c];
    for (std::size_t r = c + 1; r < d; ++r) {
      const double f = m[r][c] / m[c][c];
      for (std::size_t k = c; k < d; ++k) m[r][k] -= f * m[c][k];
    }
  }
  return std::fabs(det);
}

template <std::size_t d>
void pulling(const std::vector<std::array<double, d>>& y, const std::vector<IndexSet>& facets,
             const IndexSet& face, std::size_t dim, std::vector<std::size_t>& chain, double& total) {
  std::size_t v0 = 0;
  bool first = true;
  face.for_each([&](std::size_t v) {
    if (first) v0 = v;
    first = false;
  });
  chain.push_back(v0);
  if (dim == 0) {
    total += simplex_det<d>(y, chain);
  } else {
    std::vector<IndexSet> sub;
    for (const auto& f : facets) {
      IndexSet s = face & f;
      if (s.count() > 0 && !(s == face)) sub.push_back(std::move(s));
    }
    for (const auto& g : maximal_subsets(std::move(sub)))
      if (!g.contains(v0)) pulling<d>(y, facets, g, dim - 1, chain, total);
  }
  chain.pop_back();
}

}  // namespace detail

// `y[i]`: the affine coordinates (R^d) of the cone's vertex i.
template <std::size_t D, class K>
double polytope_volume(const Cone<D, K>& c, const std::vector<std::array<double, D - 1>>& y) {
  constexpr std::size_t d = D - 1;
  const auto facets = facet_vertex_sets(c);
  IndexSet all(c.num_vertices());
  for (std::size_t i = 0; i < c.num_vertices(); ++i) all.insert(i);
  std::vector<std::size_t> chain;
  double total = 0;
  detail::pulling<d>(y, facets, all, d, chain, total);
  double fact = 1;
  for (std::size_t i = 2; i <= d; ++i) fact *= static_cast<double>(i);
  return total / fact;
}

}  // namespace nvis
