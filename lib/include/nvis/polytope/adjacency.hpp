#pragma once
// The combinatorial adjacency test of the double description method: two
// extreme rays u, w of a pointed cone are adjacent (span an edge) iff no other
// extreme ray lies on every constraint hyperplane that both lie on. The
// smallest face containing u and w is cut out by exactly those hyperplanes,
// whether or not the constraint list has redundant members, so the test is
// correct for non-simple polytopes (Fukuda and Prodon 1996, Prop. 7).
#include <cstddef>
#include <cstdint>
#include <vector>

#include "nvis/kernels/budget.hpp"
#include "nvis/polytope/bit_rows.hpp"
#include "nvis/polytope/index_set.hpp"

namespace nvis {

// The test among a fixed set of m rays, for all their pairs: each ray's
// constraints and each constraint's rays (among the m) as rows of bits. A
// pair is adjacent iff the rays on all its common constraints are the pair
// alone; the AND over those constraints runs word by word and stops at the
// first word holding a third ray, so an accepted pair costs
// (common constraints) x m/64 words instead of the m x (constraints)/64 of a
// scan over candidates.
class AdjacencyTest {
 public:
  // `on[among[i]]`: the constraints of ray i, all below `num_constraints`.
  AdjacencyTest(const std::vector<IndexSet>& on, const std::vector<std::uint32_t>& among,
                std::size_t num_constraints, std::size_t min_common)
      : constraints_of_(among.size(), num_constraints),
        rays_on_(num_constraints, among.size()),
        min_common_(min_common) {
    for (std::size_t i = 0; i < among.size(); ++i)
      on[among[i]].for_each([&](std::size_t c) {
        constraints_of_.set(i, c);
        rays_on_.set(c, i);
      });
  }

  // Are rays a and b (positions in `among`) adjacent?
  bool adjacent(std::size_t a, std::size_t b) {
    const std::uint64_t *ca = constraints_of_.row(a), *cb = constraints_of_.row(b);
    const std::size_t cw = constraints_of_.words();
    std::size_t count = 0;
    for (std::size_t i = 0; i < cw; ++i) count += popcount64(ca[i] & cb[i]);
    if (count < min_common_) return false;
    common_.clear();
    for (std::size_t i = 0; i < cw; ++i)
      for (std::uint64_t x = ca[i] & cb[i]; x; x &= x - 1) common_.push_back(i * 64 + countr_zero64(x));
    const std::size_t m = constraints_of_.rows();
    for (std::size_t i = 0; i < rays_on_.words(); ++i) {
      // Start from the rays of word i (with no common constraint every ray
      // is on all of them).
      std::uint64_t x = m >= 64 * (i + 1) ? ~std::uint64_t{0} : (std::uint64_t{1} << (m % 64)) - 1;
      for (std::size_t c : common_)
        if (!(x &= rays_on_.row(c)[i])) break;
      if (a / 64 == i) x &= ~(std::uint64_t{1} << (a % 64));
      if (b / 64 == i) x &= ~(std::uint64_t{1} << (b % 64));
      if (x) return false;
    }
    return true;
  }

  // f(a, b) for every adjacent pair a < b, in the order of the pair loop
  // over adjacent(a, b). Most pairs fail the count of common constraints
  // (99 % on the n = 4 split chains); instead of a popcount per pair, each
  // ray a adds the rows of its constraints into bit-sliced counters, 64 rays
  // per word, so only the rays b that reach min_common are tested.
  template <class F>
  void for_each_adjacent(F&& f) {
    const std::size_t m = constraints_of_.rows();
    for (std::size_t a = 0; a < m; ++a)
      for_each_candidate(
          a, a / 64,
          [&](std::size_t i) {
            return i == a / 64 ? (a % 64 == 63 ? 0 : ~std::uint64_t{0} << (a % 64 + 1)) : ~std::uint64_t{0};
          },
          f);
  }

  // f(a, b) for every adjacent pair with a in `from` and b in `to` (masks
  // over the rays, rays_words() words each): the pairs the double
  // description step needs, rays on opposite sides of a hyperplane.
  template <class F>
  void for_each_adjacent_across(const std::vector<std::uint64_t>& from, const std::vector<std::uint64_t>& to,
                                F&& f) {
    for (std::size_t i = 0; i < from.size(); ++i)
      for (std::uint64_t x = from[i]; x; x &= x - 1)
        for_each_candidate(
            i * 64 + countr_zero64(x), 0, [&](std::size_t j) { return to[j]; }, f);
  }

  std::size_t rays_words() const { return rays_on_.words(); }

 private:
  // f(a, b) for the rays b of words first.. that `mask(word)` keeps, reach
  // min_common and pass adjacent(a, b).
  template <class M, class F>
  void for_each_candidate(std::size_t a, std::size_t first, M&& mask, F& f) {
    const std::size_t m = constraints_of_.rows(), w = rays_on_.words();
    charge_budget(w);  // budget.hpp: one ray's candidates at a time
    plane_.resize((planes + 1) * w);
    count_common(a, first);
    for (std::size_t i = first; i < w; ++i)
      for (std::uint64_t x = reaches(i) & mask(i); x; x &= x - 1) {
        const std::size_t b = i * 64 + countr_zero64(x);
        if (b < m && adjacent(a, b)) f(a, b);
      }
  }

  // The counters of for_each_adjacent: per word i of rays, the number of
  // a's constraints each ray is on, as bit planes (bit k of plane_[j w + i]
  // is bit j of ray 64 i + k's count), then the rays whose count passed what
  // the planes hold (plane_[planes w + i]). Separate planes keep the adds
  // free of branches and vectorizable.
  static constexpr std::size_t planes = 4;

  void count_common(std::size_t a, std::size_t first) {
    const std::size_t w = rays_on_.words();
    std::uint64_t* p = plane_.data();
    for (std::size_t j = 0; j <= planes; ++j)
      for (std::size_t i = first; i < w; ++i) p[j * w + i] = 0;
    const std::uint64_t* ca = constraints_of_.row(a);
    for (std::size_t c = 0; c < constraints_of_.words(); ++c)
      for (std::uint64_t x = ca[c]; x; x &= x - 1) {
        const std::uint64_t* row = rays_on_.row(c * 64 + countr_zero64(x));
        for (std::size_t i = first; i < w; ++i) {
          std::uint64_t carry = row[i];
          for (std::size_t j = 0; j < planes; ++j) {
            const std::uint64_t b = p[j * w + i];
            p[j * w + i] = b ^ carry;
            carry &= b;
          }
          p[planes * w + i] |= carry;
        }
      }
  }

  // The rays of word i whose count is at least min_common.
  std::uint64_t reaches(std::size_t i) const {
    const std::size_t w = rays_on_.words();
    const std::uint64_t saturated = plane_[planes * w + i];
    if (min_common_ >= (std::size_t{1} << planes)) return saturated;
    std::uint64_t ge = 0, eq = ~std::uint64_t{0};
    for (std::size_t j = planes; j-- > 0;) {
      const std::uint64_t b = plane_[j * w + i];
      if ((min_common_ >> j) & 1) {
        eq &= b;
      } else {
        ge |= eq & b;
        eq &= ~b;
      }
    }
    return saturated | ge | eq;
  }

  BitRows constraints_of_, rays_on_;
  std::size_t min_common_;
  std::vector<std::size_t> common_;
  std::vector<std::uint64_t> plane_;
};

}  // namespace nvis
