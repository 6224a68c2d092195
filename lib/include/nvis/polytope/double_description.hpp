#pragma once
// The double description method (Motzkin et al. 1953; Fukuda and Prodon
// 1996): the extreme rays of {x : g_k . x >= 0 for all k}, built one
// constraint at a time from the whole space. Each step is the split of the
// current cone by the constraint's hyperplane, keeping the positive part,
// with the same combinatorial adjacency test as the Bajaj-Pascucci split.
// Each constraint and each row of a step's pair test is charged to the
// thread's budget (budget.hpp).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "nvis/kernels/budget.hpp"
#include "nvis/kernels/error.hpp"
#include "nvis/kernels/sign.hpp"
#include "nvis/polytope/adjacency.hpp"
#include "nvis/polytope/index_set.hpp"

namespace nvis {

template <std::size_t D, class K>
class DoubleDescription {
 public:
  using Vec = typename K::template Vec<D>;

  DoubleDescription() {
    for (std::size_t i = 0; i < D; ++i)
      lineality_.push_back(K::template make_vec<D>([i](auto tag) {
        using T = typename decltype(tag)::type;
        std::array<T, D> e;
        for (auto& x : e) x = T(0);
        e[i] = T(1);
        return e;
      }));
  }

  // Add the constraint g . x >= 0, known by the index k.
  void add(const Vec& g, std::size_t k) {
    charge_budget(rays_.size() + lineality_.size());
    if (!cut_lineality(g, k)) cut_rays(g, k);
    processed_.insert(k);
    ++count_;
    check_ray_count();
  }

  std::size_t lineality_dimension() const { return lineality_.size(); }
  const std::vector<Vec>& rays() const { return rays_; }
  // tight()[r]: the constraints ray r lies on.
  const std::vector<IndexSet>& tight() const { return tight_; }

 private:
  // While the cone still contains lines, a constraint that is not zero on
  // them turns one of them into a ray and projects the rest along it.
  bool cut_lineality(const Vec& g, std::size_t k) {
    std::size_t pick = lineality_.size();
    Sign s = Sign::Zero;
    for (std::size_t i = 0; i < lineality_.size() && pick == lineality_.size(); ++i)
      if ((s = K::sign_dot(g, lineality_[i])) != Sign::Zero) pick = i;
    if (pick == lineality_.size()) return false;
    const Vec w = s == Sign::Positive ? lineality_[pick] : K::negate(lineality_[pick]);
    lineality_.erase(lineality_.begin() + static_cast<std::ptrdiff_t>(pick));
    for (auto& l : lineality_)
      if (K::sign_dot(g, l) != Sign::Zero) l = K::combine(g, w, l);
    for (std::size_t r = 0; r < rays_.size(); ++r) {
      if (K::sign_dot(g, rays_[r]) != Sign::Zero) rays_[r] = K::combine(g, w, rays_[r]);
      tight_[r].insert(k);
    }
    rays_.push_back(w);
    tight_.push_back(processed_);
    return true;
  }

  void cut_rays(const Vec& g, std::size_t k) {
    std::vector<std::uint32_t> pos, neg, all;
    std::vector<Sign> sign(rays_.size());
    for (std::size_t r = 0; r < rays_.size(); ++r) {
      // Exact signs (a ray on g) make this loop dearer than the pair tests.
      if (r % 64 == 63) charge_budget(64);
      sign[r] = K::sign_dot(g, rays_[r]);
      all.push_back(static_cast<std::uint32_t>(r));
      if (sign[r] == Sign::Positive) pos.push_back(static_cast<std::uint32_t>(r));
      if (sign[r] == Sign::Negative) neg.push_back(static_cast<std::uint32_t>(r));
    }
    const std::size_t pointed_dim = D - lineality_.size();
    const std::size_t min_common = pointed_dim >= 2 ? pointed_dim - 2 : 0;
    std::size_t width = 0;
    for (const auto& t : tight_) width = std::max(width, t.words() * 64);
    check_floating_work(static_cast<double>(pos.size()) * static_cast<double>(neg.size()));
    AdjacencyTest test(tight_, all, width, min_common);
    std::vector<Vec> rays;
    std::vector<IndexSet> tight;
    // One step can test hundreds of millions of pairs: charged per row.
    for (std::uint32_t p : pos) {
      charge_budget(neg.size());
      for (std::uint32_t q : neg)
        if (test.adjacent(p, q)) {
          check_floating_cap(rays.size());
          rays.push_back(K::combine(g, rays_[p], rays_[q]));
          tight.push_back(tight_[p] & tight_[q]);
          tight.back().insert(k);
        }
    }
    for (std::size_t r = 0; r < rays_.size(); ++r) {
      if (sign[r] == Sign::Negative) continue;
      rays.push_back(rays_[r]);
      tight.push_back(tight_[r]);
      if (sign[r] == Sign::Zero) tight.back().insert(k);
    }
    rays_ = std::move(rays);
    tight_ = std::move(tight);
  }

  // The rays are the facets of the cone spanned by the k constraints so far,
  // a cone of dimension D - l (l: the lineality left), which the Upper Bound
  // Theorem bounds (McMullen 1970). A certified kernel never exceeds the
  // bound; an unsound one (Double) can, with inconsistent signs, grow the ray
  // set without end, so it is stopped with an error instead of hanging
  // (tests/test_fuzz_regressions.cpp). It is also held to a fixed cap: on
  // exactly degenerate input its rounded signs see a perturbed cone in
  // general position, whose facets are legitimately many (an n = 5 face
  // pair that Exact settles in milliseconds passed 287,000 rays at 30
  // generators, within the bound's 1.3 million) and whose steps then take
  // seconds each, so the bound alone leaves it running for hours.
  void check_ray_count() const {
    if constexpr (!K::certified) {
      const std::size_t d = lineality_.size() < D ? D - lineality_.size() - 1 : 0;
      if (static_cast<double>(rays_.size()) > 4 * upper_bound(count_, d) + 64)
        throw Error("cone.inconsistent",
                    "the kernel's signs are inconsistent: the double description produced " +
                        std::to_string(rays_.size()) + " rays, more than a cone of " +
                        std::to_string(count_) + " generators can have");
    }
    check_floating_cap(rays_.size());
  }

  // The pairs a floating kernel's steps may test in all, checked before each
  // step: near the ray cap one step alone tests hundreds of millions.
  void check_floating_work(double step_pairs) {
    if constexpr (!K::certified) {
      pairs_ += step_pairs;
      if (pairs_ > kFloatingPairLimit)
        throw Error("cone.floating_limit",
                    "the double description of a floating-point kernel passed " +
                        std::to_string(static_cast<long long>(kFloatingPairLimit)) +
                        " adjacency tests, its cap; a certified kernel (filtered) gives the "
                        "exact cone");
    }
  }

  // Checked inside a step too, so that one step cannot build a huge set.
  static void check_floating_cap(std::size_t rays) {
    if constexpr (!K::certified)
      if (rays > kFloatingRayLimit)
        throw Error("cone.floating_limit",
                    "the double description of a floating-point kernel passed " +
                        std::to_string(kFloatingRayLimit) +
                        " rays, its cap; a certified kernel (filtered) gives the exact cone");
  }

  // Over twice the most facets seen for a face pair in general position
  // (27,878: two random 4-simplices, the largest of 40 seeded pairs of
  // bench/stability/polytope_inputs.hpp), so that the cap stops a floating
  // kernel only where rounding has inflated the cone.
  static constexpr std::size_t kFloatingRayLimit = std::size_t(1) << 16;
  // Likewise over twice the most pairs those 40 pairs' hulls tested (1.15e8).
  static constexpr double kFloatingPairLimit = 268435456.0;  // 2^28

  // The largest number of facets of a d-polytope with m vertices.
  static double upper_bound(std::size_t m, std::size_t d) {
    const auto choose = [](double a, double b) {
      if (b < 0 || a < b) return 0.0;
      double r = 1;
      for (double i = 1; i <= b; ++i) r = r * (a - b + i) / i;
      return r;
    };
    const double md = static_cast<double>(m), h = std::floor(static_cast<double>(d) / 2),
                 c = std::ceil(static_cast<double>(d) / 2);
    return choose(md - c, h) + choose(md - h - 1, c - 1);
  }

  std::vector<Vec> lineality_;
  std::vector<Vec> rays_;
  std::vector<IndexSet> tight_;
  IndexSet processed_;
  std::size_t count_ = 0;
  double pairs_ = 0;
};

}  // namespace nvis
