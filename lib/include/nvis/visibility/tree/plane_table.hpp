#pragma once
// The distinct hyperplanes of a visibility structure, found up to a nonzero
// factor. Neighbouring occluders share edges (the faces of one beam, collinear
// edges along a row of beams), and a shared (n-2)-flat is one hyperplane of
// the line space (Sect. 3.2). The builder (builder.hpp) inserts it once: a
// later occluder's copy reuses the node's plane, and a cell below that node
// is known to lie on one side of it. Without this, every vertex born on the
// hyperplane has a zero sign against the copy, which a filtered kernel can
// only certify exactly.
//
// Candidates are looked up by a hash; equality is then decided exactly, so a
// hash can only miss a copy, never confuse two hyperplanes. A certified
// kernel's key is a function of the exact ray (plane_key.hpp), the same for
// every multiple and for Filtered and Exact alike, so every copy is found,
// and the copies found (hence the known sides in builder.hpp and the tree)
// depend on exact values only. A key of rounded doubles did not: Filtered
// rounded its interval, Exact its exact value, and a copy near a grid line
// fell in one bucket with one kernel and in two with the other, so Filtered
// and Exact built trees of different shapes (docs/fuzzing.md, finding 4;
// tests/test_fuzz_found_visibility.cpp). Double keeps the rounded key.
//
// Two planes that are an occluder's boundary flats, through double points,
// are the same iff one flat's points lie on the other (same_flat, flat.hpp):
// small orientations of the points, where the planes' parallelism (every
// 2x2 minor zero) needs their exact values. Most planes of a wall of tiles
// are such copies (682 of 780 on a windowed wall of 640 triangles).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <unordered_map>
#include <vector>

#include "nvis/geometry/flat.hpp"
#include "nvis/geometry/line_space.hpp"
#include "nvis/kernels/sign.hpp"
#include "nvis/visibility/tree/plane_key.hpp"

namespace nvis {

// A stored hyperplane equal to a query h: h = sign * planes[index] (times a
// positive factor).
struct SamePlane {
  std::uint32_t index = 0;
  int sign = 1;
};

// The (n-2)-flat through these points, when a plane is known as one.
template <std::size_t n>
using FlatPoints = std::array<HPoint<n>, n - 1>;

template <class K, std::size_t n>
class PlaneTable {
 public:
  static constexpr std::size_t D = line_space_dim<n>;
  using Vec = typename K::template Vec<D>;

  // `flat`, when given, is the flat h is dual to, through affine points.
  void add(std::uint32_t index, const Vec& h, const FlatPoints<n>* flat = nullptr) {
    buckets_[key(h)].push_back({index, h, flat ? std::optional(*flat) : std::nullopt});
  }

  std::optional<SamePlane> find(const Vec& h, const FlatPoints<n>* flat = nullptr) const {
    const auto it = buckets_.find(key(h));
    if (it == buckets_.end()) return std::nullopt;
    for (const auto& e : it->second)
      if ((e.flat && flat) ? same_flat<K, n>(*e.flat, *flat) : parallel(e.plane, h))
        return SamePlane{e.index, to_int(K::sign_dot(e.plane, h))};
    return std::nullopt;
  }

 private:
  struct Entry {
    std::uint32_t index;
    Vec plane;
    std::optional<FlatPoints<n>> flat;
  };

  static bool parallel(const Vec& a, const Vec& b) {
    for (std::size_t i = 0; i < D; ++i)
      for (std::size_t j = i + 1; j < D; ++j) {
        const Sign s = K::sign_apply(
            [i, j](auto, const auto& x, const auto& y) {
              using T = std::decay_t<decltype(x[0])>;
              return T(x[i] * y[j] - x[j] * y[i]);
            },
            a, b);
        if (s != Sign::Zero) return false;
      }
    return true;
  }

  static std::uint64_t key(const Vec& h) {
    if constexpr (K::certified)
      return plane_key<K, D>(h);
    else
      return rounded_key(K::approx(h));
  }

  // The direction rounded to 2^-24 after scaling the largest component to
  // +1, so that h and -h, and positive multiples, share a key (up to
  // rounding at a grid line, which Double's inexact values make moot).
  static std::uint64_t rounded_key(const std::array<double, D>& a) {
    std::size_t big = 0;
    for (std::size_t k = 1; k < D; ++k)
      if (std::fabs(a[k]) > std::fabs(a[big])) big = k;
    std::uint64_t out = 1469598103934665603ull;
    for (std::size_t k = 0; k < D; ++k) {
      const double x = a[big] != 0 ? a[k] / a[big] : 0;
      out = (out ^ std::uint64_t(std::llround(std::ldexp(x, 24)))) * 1099511628211ull;
    }
    return out;
  }

  std::unordered_map<std::uint64_t, std::vector<Entry>> buckets_;
};

// The distinct hyperplanes among all the blockers' planes, each class named
// by its first member. The builder (builder.hpp) resolves each blocker's
// planes once, in the blockers' order, so which planes count as one does
// not depend on the order in which the tree's leaves are visited.
template <class K, std::size_t n>
class DistinctPlanes {
 public:
  using Vec = typename PlaneTable<K, n>::Vec;

  // h = sign * (the class's first member), times a positive factor; `flat`
  // as in PlaneTable::add.
  SamePlane resolve(const Vec& h, const FlatPoints<n>* flat = nullptr) {
    if (const auto same = table_.find(h, flat)) return *same;
    table_.add(count_, h, flat);
    return {count_++, 1};
  }

  std::size_t size() const { return count_; }

 private:
  PlaneTable<K, n> table_;
  std::uint32_t count_ = 0;
};

}  // namespace nvis
