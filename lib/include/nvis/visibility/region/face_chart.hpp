#pragma once
// An affine chart of a face's hyperplane H_alpha: the coordinates of
// R^(n+1) but one, x_m, which alpha(x) = 0 fixes (m is the largest of
// alpha's exactly nonzero coordinates, so the chart is well conditioned). A point x of H_alpha maps
// to x without x_m; a covector u of R^(n+1) maps to its restriction to
// H_alpha, sign(alpha_m) (alpha_m u_k - u_m alpha_k), whose sign on a
// point of H_alpha is the sign of u there. Polytopes of the face (the part
// of A seen from a point, the lines of a cell through a point) are cones of
// R^n in this chart, built and split by the kernel's certified predicates.
#include <array>
#include <cmath>
#include <cstddef>
#include <optional>
#include <vector>

#include "nvis/polytope/cone.hpp"
#include "nvis/polytope/split.hpp"
#include "nvis/visibility/shaft/line_maps.hpp"

namespace nvis {

template <class K, std::size_t n>
class FaceChart {
 public:
  using Vec = typename K::template Vec<n>;
  using Region = Cone<n, K>;

  explicit FaceChart(const HVec<K, n>& alpha) : alpha_vec_(alpha) {
    const auto a = rounded<K, n + 1>(alpha, true);
    // Only a coordinate that is exactly nonzero can be dropped (one is: H is
    // not the hyperplane at infinity); rounding can flush a small one to
    // zero beside a huge one (fuzz frames span 2^-1000 .. 2^960).
    bool found = false;
    for (std::size_t k = 0; k < n; ++k) {
      const Sign t = sign_of_coordinate<K, n + 1>(alpha, k);
      if (t == Sign::Zero || (found && !(std::fabs(a[k]) > std::fabs(a[drop_])))) continue;
      drop_ = k;
      sign_ = to_int(t);
      found = true;
    }
    for (std::size_t k = 0; k <= n; ++k) alpha_[k] = a[k];
  }

  std::size_t dropped() const { return drop_; }
  int sign() const { return sign_; }

  Vec point(const HVec<K, n>& x) const {
    return K::template apply<n>(
        [m = drop_](auto, const auto& v) {
          using T = std::decay_t<decltype(v[0])>;
          std::array<T, n> t;
          for (std::size_t k = 0, j = 0; k <= n; ++k)
            if (k != m) t[j++] = T(v[k]);
          return t;
        },
        x);
  }

  Vec covector(const HVec<K, n>& u) const {
    return K::template apply<n>(
        [m = drop_, s = sign_](auto, const auto& w, const auto& a) {
          using T = std::decay_t<decltype(w[0])>;
          std::array<T, n> t;
          for (std::size_t k = 0, j = 0; k <= n; ++k)
            if (k != m) t[j++] = s > 0 ? T(a[m] * w[k] - w[m] * a[k]) : T(w[m] * a[k] - a[m] * w[k]);
          return t;
        },
        u, alpha_vec_);
  }

  Region hull(const std::vector<HVec<K, n>>& pts) const {
    std::vector<Vec> t;
    for (const auto& x : pts) t.push_back(point(x));
    return Region::hull(t);
  }

  // The region's lines through p, clipped by a cone of line space: the
  // points x of the region with h . (x ^ p) > 0 for every facet h (closed
  // parts; empty when a facet leaves nothing).
  std::optional<Region> clip_to_cone(Region r, const LineCone<K, n>& cone, const HVec<K, n>& p) const {
    for (const auto& f : cone.facets()) {
      auto parts = split(r, covector(through_point<K, n>(f, p)));
      if (!parts.positive) return std::nullopt;
      r = std::move(*parts.positive);
    }
    return r;
  }

  // The vertex centroid of a region, lifted to H_alpha, in doubles from
  // canonically rounded vertices (the same on every certified kernel): a
  // point inside a full-dimensional region, up to that rounding.
  std::optional<Point<n>> centroid(const Region& r) const {
    Point<n> c{};
    for (const auto& v : r.vertices()) {
      const Point<n> p = lift(rounded<K, n>(v, true));
      if (!is_finite<n>(p)) return std::nullopt;
      for (std::size_t i = 0; i < n; ++i) c[i] += p[i] / static_cast<double>(r.num_vertices());
    }
    return c;
  }

  // The homogeneous point of H_alpha with chart coordinates c, in doubles.
  std::array<double, n + 1> full(const std::array<double, n>& c) const {
    std::array<double, n + 1> x{};
    double dot = 0;
    for (std::size_t k = 0, j = 0; k <= n; ++k)
      if (k != drop_) dot += alpha_[k] * (x[k] = c[j++]);
    x[drop_] = -dot / alpha_[drop_];
    return x;
  }

  Point<n> lift(const std::array<double, n>& c) const {
    const auto x = full(c);
    Point<n> q;
    for (std::size_t i = 0; i < n; ++i) q[i] = x[i] / x[n];
    return q;
  }

 private:
  HVec<K, n> alpha_vec_;
  std::size_t drop_ = 0;
  int sign_ = 1;
  std::array<double, n + 1> alpha_{};
};

}  // namespace nvis
