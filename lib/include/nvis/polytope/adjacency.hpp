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

 private:
  BitRows constraints_of_, rays_on_;
  std::size_t min_common_;
  std::vector<std::size_t> common_;
};

}  // namespace nvis
