#pragma once
// The configuration of two convex (n-1)-faces A and B (Theorem 4, Sect.
// 4.3.4-4.3.5), decided exactly from the sides of each face's vertices
// against the other face's supporting hyperplane:
//   regular   neither hyperplane meets the other face;
//   boundary  a hyperplane meets the other face, but only on its relative
//             boundary (some vertices on it, all others strictly on one side);
//   interior  a hyperplane has vertices of the other face strictly on both
//             sides, so it cuts that face's relative interior.
// Faces with one supporting hyperplane are an error (rule faces.coplanar).
#include <array>
#include <cstddef>
#include <string_view>
#include <vector>

#include "nvis/geometry/face.hpp"
#include "nvis/geometry/orientation.hpp"
#include "nvis/kernels/error.hpp"
#include "nvis/kernels/sign.hpp"

namespace nvis {

enum class Configuration { Regular, Boundary, Interior };

constexpr std::string_view to_string(Configuration c) {
  switch (c) {
    case Configuration::Regular:
      return "regular";
    case Configuration::Boundary:
      return "boundary";
    case Configuration::Interior:
      return "interior";
  }
  return "?";
}

// A homogeneous point or a hyperplane covector of the n-space, as a kernel
// vector of R^(n+1).
template <class K, std::size_t n>
using HVec = typename K::template Vec<n + 1>;

// The covector c of H_F with c . x = det(span_0, ..., span_(n-1), x): linear
// in the last row, so c_k is the determinant with e_k there.
template <class K, std::size_t n>
HVec<K, n> hyperplane_covector(const Face<n>& f) {
  const auto span = f.span;
  return K::template make_vec<n + 1>([span](auto tag) {
    using T = typename decltype(tag)::type;
    std::array<T, n + 1> c;
    std::array<HPoint<n>, n + 1> rows;
    for (std::size_t i = 0; i < n; ++i) rows[i] = span[i];
    for (std::size_t k = 0; k <= n; ++k) {
      rows[n] = basis_point<n>(k);
      c[k] = determinant<T, n + 1>(rows);
    }
    return c;
  });
}

// A homogeneous point as a kernel vector.
template <class K, std::size_t n>
HVec<K, n> hpoint_vec(const HPoint<n>& h) {
  return K::template make_vec<n + 1>([h](auto tag) {
    using T = typename decltype(tag)::type;
    std::array<T, n + 1> v;
    for (std::size_t i = 0; i <= n; ++i) v[i] = T(h[i]);
    return v;
  });
}

// The face's vertices (x, 1) as kernel vectors: positive multiples of the
// points, which keeps every line a ^ b oriented from a to b.
template <class K, std::size_t n>
std::vector<HVec<K, n>> vertex_vecs(const Face<n>& f) {
  std::vector<HVec<K, n>> out;
  for (const auto& p : f.vertices) out.push_back(hpoint_vec<K, n>(homogeneous<n>(p)));
  return out;
}

// Which sides of a hyperplane a set of points occupies.
struct Sides {
  bool positive = false, negative = false, zero = false;
  bool cuts() const { return positive && negative; }
  bool touches() const { return zero; }
};

template <class K, std::size_t D>
Sides sides_of(const typename K::template Vec<D>& h, const std::vector<typename K::template Vec<D>>& pts) {
  Sides s;
  for (const auto& p : pts) {
    const Sign t = K::sign_dot(h, p);
    s.positive = s.positive || t == Sign::Positive;
    s.negative = s.negative || t == Sign::Negative;
    s.zero = s.zero || t == Sign::Zero;
  }
  return s;
}

template <class K, std::size_t n>
struct FacePair {
  std::vector<HVec<K, n>> a, b;  // vertices
  HVec<K, n> ha, hb;             // supporting hyperplanes
  Sides b_against_ha, a_against_hb;
  Configuration configuration = Configuration::Regular;
};

template <class K, std::size_t n>
FacePair<K, n> classify(const Face<n>& A, const Face<n>& B) {
  FacePair<K, n> p{vertex_vecs<K, n>(A),
                   vertex_vecs<K, n>(B),
                   hyperplane_covector<K, n>(A),
                   hyperplane_covector<K, n>(B),
                   {},
                   {},
                   Configuration::Regular};
  p.b_against_ha = sides_of<K, n + 1>(p.ha, p.b);
  p.a_against_hb = sides_of<K, n + 1>(p.hb, p.a);
  // B spans a hyperplane, so all of B on H_A means H_B = H_A.
  if (!p.b_against_ha.positive && !p.b_against_ha.negative)
    throw Error("faces.coplanar",
                "the two faces lie in the same hyperplane, so no line stabs both (Theorem 3 excludes "
                "lines in a face's hyperplane)");
  if (p.b_against_ha.cuts() || p.a_against_hb.cuts())
    p.configuration = Configuration::Interior;
  else if (p.b_against_ha.touches() || p.a_against_hb.touches())
    p.configuration = Configuration::Boundary;
  return p;
}

}  // namespace nvis
