#pragma once
// A convex (n-1)-face of the n-space: the convex hull of its points, which
// must span a hyperplane H_F and lie in it exactly. Built once with a kernel
// K, whose predicates decide which points are vertices and which (n-2)-flats
// bound it; the flats are oriented as in the proof of Theorem 3, so that a
// line stabs the face iff all its signs against them are >= 0 or all <= 0.
#include <algorithm>
#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "nvis/geometry/flat.hpp"
#include "nvis/geometry/line_space.hpp"
#include "nvis/geometry/orientation.hpp"
#include "nvis/geometry/point.hpp"
#include "nvis/kernels/budget.hpp"
#include "nvis/kernels/error.hpp"

namespace nvis {

template <std::size_t n>
struct Face {
  std::vector<Point<n>> vertices;   // the extreme points, in input order
  std::array<HPoint<n>, n> span;    // n affinely independent points of H_F
  std::vector<Flat<n>> boundary;    // the facets, oriented (Theorem 3)
  HPoint<n> off_plane;              // a basis vector e_k not in H_F
};

namespace detail {

// The points without repeats, first occurrences in input order. By sorting,
// O(k log k): the quadratic scan it replaces ran before the size cap, so a
// face of 100,000 points took seconds to be refused. `<` on arrays treats
// 0.0 and -0.0 as equal, as `==` does, so equal points sort together.
template <std::size_t n>
std::vector<Point<n>> distinct_points(const std::vector<Point<n>>& pts) {
  for (std::size_t i = 0; i < pts.size(); ++i)
    if (!is_finite<n>(pts[i]))
      throw Error("point.finite", "point " + std::to_string(i) + " of the face has a NaN or infinite coordinate");
  std::vector<std::size_t> order(pts.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&pts](std::size_t a, std::size_t b) { return pts[a] < pts[b]; });
  std::vector<bool> first(pts.size(), false);
  for (std::size_t i = 0; i < order.size(); ++i)
    first[order[i]] = i == 0 || !(pts[order[i - 1]] == pts[order[i]]);
  std::vector<Point<n>> out;
  for (std::size_t i = 0; i < pts.size(); ++i)
    if (first[i]) out.push_back(pts[i]);
  return out;
}

// Is the wedge of these homogeneous points nonzero (are they independent)?
template <class K, std::size_t n, std::size_t k>
bool independent(const std::array<HPoint<n>, k>& pts) {
  constexpr std::size_t size = binomial(n + 1, k);
  for (std::size_t c = 0; c < size; ++c) {
    const Sign s = K::sign([&pts, c](auto tag) {
      using T = typename decltype(tag)::type;
      return wedge_points<T, n + 1, k>(pts).c[c];
    });
    if (s != Sign::Zero) return true;
  }
  return false;
}

template <class K, std::size_t n, std::size_t k>
void grow_basis(const std::vector<Point<n>>& pts, std::array<HPoint<n>, n>& basis, std::size_t& rank) {
  if constexpr (k <= n) {
    if (rank + 1 != k) return;
    for (const auto& p : pts) {
      std::array<HPoint<n>, k> trial;
      for (std::size_t i = 0; i + 1 < k; ++i) trial[i] = basis[i];
      trial[k - 1] = homogeneous<n>(p);
      // A point already in the basis is dependent on it; a floating kernel
      // could take the rounding noise of that wedge for independence.
      bool repeated = false;
      for (std::size_t i = 0; i + 1 < k; ++i) repeated = repeated || trial[i] == trial[k - 1];
      if (!repeated && independent<K, n, k>(trial)) {
        basis[k - 1] = trial[k - 1];
        rank = k;
        break;
      }
    }
    grow_basis<K, n, k + 1>(pts, basis, rank);
  }
}

// orientation(r1, ..., r(n-1), x, g): the side of x against the flat r within
// H_F, made a full determinant with the off-plane point g.
template <class K, std::size_t n>
Sign in_plane_side(const std::array<HPoint<n>, n - 1>& r, const HPoint<n>& x, const HPoint<n>& g) {
  std::array<HPoint<n>, n + 1> rows;
  for (std::size_t i = 0; i + 1 < n; ++i) rows[i] = r[i];
  rows[n - 1] = x;
  rows[n] = g;
  return orientation<K, n + 1>(rows);
}

inline constexpr double max_face_work = 2e7;

// The facet search's cost for k points, binomial(k, n-1) k, in doubles: in
// std::size_t, binomial(k, 4) overflowed from about 100,000 points on, and
// the wrapped value let such a face through the cap to a search of 10^25
// steps.
inline double face_work(std::size_t k, std::size_t n) {
  if (k + 1 < n) return 0;
  // binomial(k, n-1) as prod (k-(n-1)+i)/i: each partial product is a
  // binomial coefficient, so it is exact while below 2^53.
  double subsets = 1;
  for (std::size_t i = 1; i < n; ++i)
    subsets = subsets * static_cast<double>(k + i - (n - 1)) / static_cast<double>(i);
  return subsets * static_cast<double>(k);
}

// The largest point count whose facet search stays within max_face_work.
inline std::size_t max_face_points(std::size_t n) {
  std::size_t k = n;
  while (face_work(k + 1, n) <= max_face_work) ++k;
  return k;
}

// Visit every k-subset of {0..m-1} in lexicographic order.
template <class F>
void for_each_subset(std::size_t m, std::size_t k, F&& f) {
  if (k > m) return;
  std::vector<std::size_t> idx(k);
  for (std::size_t i = 0; i < k; ++i) idx[i] = i;
  while (true) {
    f(idx);
    std::size_t i = k;
    while (i > 0 && idx[i - 1] == m - k + i - 1) --i;
    if (i == 0) return;
    ++idx[i - 1];
    for (std::size_t j = i; j < k; ++j) idx[j] = idx[j - 1] + 1;
  }
}

}  // namespace detail

template <class K, std::size_t n>
Face<n> make_face(const std::vector<Point<n>>& input) {
  static_assert(n >= 2 && n <= 5, "nvis supports dimensions 2 to 5");
  const auto pts = detail::distinct_points<n>(input);
  if (pts.size() < n)
    throw Error("face.too_few_points", "a face of the " + std::to_string(n) + "-space needs at least " +
                                           std::to_string(n) + " distinct points, got " +
                                           std::to_string(pts.size()));
  // The facets are found among all (n-1)-subsets, each checked against every
  // point: refuse inputs whose cost would make a query hang.
  if (detail::face_work(pts.size(), n) > detail::max_face_work)
    throw Error("face.too_many_points", "a face of the " + std::to_string(n) + "-space may have at most " +
                                            std::to_string(detail::max_face_points(n)) + " distinct points, got " +
                                            std::to_string(pts.size()));
  Face<n> face;
  std::size_t rank = 1;
  face.span[0] = homogeneous<n>(pts[0]);
  detail::grow_basis<K, n, 2>(pts, face.span, rank);
  if (rank < n)
    throw Error("face.degenerate", "the face's points span a flat of dimension " + std::to_string(rank - 1) +
                                       ", not a hyperplane (dimension " + std::to_string(n - 1) + ")");
  std::array<HPoint<n>, n + 1> rows;
  for (std::size_t i = 0; i < n; ++i) rows[i] = face.span[i];
  for (std::size_t i = 0; i < pts.size(); ++i) {
    rows[n] = homogeneous<n>(pts[i]);
    // A span point lies in its own hyperplane; a floating kernel need not
    // see the exact zero of a determinant with a repeated row.
    bool in_span = false;
    for (std::size_t j = 0; j < n; ++j) in_span = in_span || rows[j] == rows[n];
    if (!in_span && orientation<K, n + 1>(rows) != Sign::Zero)
      throw Error("face.not_planar", "point " + std::to_string(i) + " of the face is not in the hyperplane of the others");
  }
  for (std::size_t k = 0; k <= n; ++k) {
    rows[n] = basis_point<n>(k);
    if (orientation<K, n + 1>(rows) != Sign::Zero) {
      face.off_plane = rows[n];
      break;
    }
  }
  // Facets: (n-1)-subsets with every point weakly on one side, deduplicated
  // by the set of points they contain.
  std::vector<std::vector<bool>> tight_sets;
  detail::for_each_subset(pts.size(), n - 1, [&](const std::vector<std::size_t>& s) {
    charge_budget(pts.size());
    std::array<HPoint<n>, n - 1> r;
    for (std::size_t i = 0; i + 1 < n; ++i) r[i] = homogeneous<n>(pts[s[i]]);
    std::vector<bool> tight(pts.size());
    Sign side = Sign::Zero;
    for (std::size_t j = 0; j < pts.size(); ++j) {
      const bool member = std::find(s.begin(), s.end(), j) != s.end();  // on the flat by definition
      const Sign t = member ? Sign::Zero : detail::in_plane_side<K, n>(r, homogeneous<n>(pts[j]), face.off_plane);
      if (t == Sign::Zero) {
        tight[j] = true;
      } else if (side == Sign::Zero) {
        side = t;
      } else if (t != side) {
        return;
      }
    }
    if (side == Sign::Zero) return;  // s does not span an (n-2)-flat
    for (const auto& t : tight_sets)
      if (t == tight) return;
    tight_sets.push_back(tight);
    face.boundary.push_back({r, to_int(side)});
  });
  // A point is a vertex iff no other point lies on every facet it lies on.
  for (std::size_t i = 0; i < pts.size(); ++i) {
    charge_budget(pts.size());
    bool vertex = true;
    for (std::size_t j = 0; j < pts.size() && vertex; ++j) {
      if (j == i) continue;
      bool covers = true;
      for (const auto& t : tight_sets) covers = covers && (!t[i] || t[j]);
      vertex = !covers;
    }
    if (vertex) face.vertices.push_back(pts[i]);
  }
  return face;
}

}  // namespace nvis
