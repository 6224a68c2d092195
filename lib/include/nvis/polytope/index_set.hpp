#pragma once
// A set of small indices (vertices or facets of a polytope) as a bit set:
// the incidence and adjacency tests of the split and of the double
// description are intersections and inclusions of such sets. Up to 128
// elements live in the object: a split builds one set per vertex of each
// part, and their allocations were a fifth of a small split's time.
#include <algorithm>
#include <bit>
#include <boost/container/small_vector.hpp>
#include <cstddef>
#include <cstdint>
#include <functional>

#include "nvis/polytope/bit_rows.hpp"

namespace nvis {

class IndexSet {
 public:
  IndexSet() = default;
  explicit IndexSet(std::size_t universe) : w_((universe + 63) / 64, 0) {}

  void resize(std::size_t universe) { w_.resize((universe + 63) / 64, 0); }
  void insert(std::size_t i) {
    grow(i);
    w_[i / 64] |= std::uint64_t{1} << (i % 64);
  }
  bool contains(std::size_t i) const { return i / 64 < w_.size() && (w_[i / 64] >> (i % 64)) & 1u; }

  std::size_t count() const {
    std::size_t c = 0;
    for (auto x : w_) c += popcount64(x);
    return c;
  }

  // Does the set hold an element >= bound?
  bool reaches(std::size_t bound) const {
    for (std::size_t i = bound / 64; i < w_.size(); ++i)
      if (w_[i] & (i == bound / 64 ? ~std::uint64_t{0} << (bound % 64) : ~std::uint64_t{0})) return true;
    return false;
  }

  // Is every element of this set in `o`?
  bool subset_of(const IndexSet& o) const {
    for (std::size_t i = 0; i < w_.size(); ++i)
      if (w_[i] & ~(i < o.w_.size() ? o.w_[i] : 0)) return false;
    return true;
  }

  friend IndexSet operator&(const IndexSet& a, const IndexSet& b) {
    IndexSet r;
    r.w_.resize(std::min(a.w_.size(), b.w_.size()));
    for (std::size_t i = 0; i < r.w_.size(); ++i) r.w_[i] = a.w_[i] & b.w_[i];
    return r;
  }

  friend bool operator==(const IndexSet& a, const IndexSet& b) {
    const std::size_t m = std::max(a.w_.size(), b.w_.size());
    for (std::size_t i = 0; i < m; ++i)
      if (a.word(i) != b.word(i)) return false;
    return true;
  }

  template <class F>
  void for_each(F&& f) const {
    for (std::size_t i = 0; i < w_.size(); ++i)
      for (std::uint64_t x = w_[i]; x; x &= x - 1) f(i * 64 + static_cast<std::size_t>(std::countr_zero(x)));
  }

  // The words of the set (bit i of word k is element 64 k + i); words past
  // words() are zero.
  std::size_t words() const { return w_.size(); }
  std::uint64_t word(std::size_t i) const { return i < w_.size() ? w_[i] : 0; }

  std::size_t hash() const {
    std::size_t h = 0;
    for (std::size_t i = 0; i < w_.size(); ++i)
      if (w_[i]) h ^= std::hash<std::uint64_t>{}(w_[i] * 0x9E3779B97F4A7C15ull + i);
    return h;
  }

 private:
  void grow(std::size_t i) {
    if (i / 64 >= w_.size()) w_.resize(i / 64 + 1, 0);
  }
  boost::container::small_vector<std::uint64_t, 2> w_;
};

// Calls f(i) for every i in both a and b, in increasing order.
template <class F>
void for_each_in_both(const IndexSet& a, const IndexSet& b, F&& f) {
  const std::size_t n = std::min(a.words(), b.words());
  for (std::size_t i = 0; i < n; ++i)
    for (std::uint64_t x = a.word(i) & b.word(i); x; x &= x - 1) f(i * 64 + countr_zero64(x));
}

struct IndexSetHash {
  std::size_t operator()(const IndexSet& s) const { return s.hash(); }
};

}  // namespace nvis
