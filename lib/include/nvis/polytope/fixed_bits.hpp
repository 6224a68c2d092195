#pragma once
// A set of indices below 64 W in W words held in the object, for the face
// count (face_count.hpp): a level of the lattice is an array of such sets,
// hashed, compared and intersected by loops of a constant length, with no
// allocation per face (IndexSet's run-time length costs a branch per word and
// a heap block past 128 elements).
#include <array>
#include <cstddef>
#include <cstdint>

#include "nvis/polytope/bit_rows.hpp"

namespace nvis {

template <std::size_t W>
class FixedBits {
 public:
  static constexpr std::size_t capacity = 64 * W;

  void insert(std::size_t i) { w_[i / 64] |= bit(i); }
  void erase(std::size_t i) { w_[i / 64] &= ~bit(i); }
  bool contains(std::size_t i) const { return (w_[i / 64] & bit(i)) != 0; }

  bool empty() const {
    for (auto x : w_)
      if (x) return false;
    return true;
  }

  std::size_t count() const {
    std::size_t c = 0;
    for (auto x : w_) c += popcount64(x);
    return c;
  }

  // The least element, or `capacity` for the empty set.
  std::size_t lowest() const {
    for (std::size_t i = 0; i < W; ++i)
      if (w_[i]) return 64 * i + countr_zero64(w_[i]);
    return capacity;
  }

  // The elements below `bound` (all of them for bound >= capacity).
  FixedBits below(std::size_t bound) const {
    FixedBits r;
    for (std::size_t i = 0; i < W; ++i)
      r.w_[i] = 64 * (i + 1) <= bound ? w_[i] : 64 * i >= bound ? 0 : w_[i] & (bit(bound) - 1);
    return r;
  }

  bool subset_of(const FixedBits& o) const {
    for (std::size_t i = 0; i < W; ++i)
      if (w_[i] & ~o.w_[i]) return false;
    return true;
  }

  template <class F>
  void for_each(F&& f) const {
    for (std::size_t i = 0; i < W; ++i)
      for (std::uint64_t x = w_[i]; x; x &= x - 1) f(64 * i + countr_zero64(x));
  }

  // SplitMix64's finalizer over the words: faces of one level differ in a
  // few low bits, which a plain xor of the words would leave in the low bits
  // that pick a slot.
  std::uint64_t hash() const {
    std::uint64_t h = 0;
    for (auto x : w_) {
      h = (h ^ x) + 0x9E3779B97F4A7C15ull;
      h = (h ^ (h >> 30)) * 0xBF58476D1CE4E5B9ull;
      h = (h ^ (h >> 27)) * 0x94D049BB133111EBull;
      h ^= h >> 31;
    }
    return h;
  }

  friend FixedBits operator&(const FixedBits& a, const FixedBits& b) {
    FixedBits r;
    for (std::size_t i = 0; i < W; ++i) r.w_[i] = a.w_[i] & b.w_[i];
    return r;
  }
  friend FixedBits operator|(const FixedBits& a, const FixedBits& b) {
    FixedBits r;
    for (std::size_t i = 0; i < W; ++i) r.w_[i] = a.w_[i] | b.w_[i];
    return r;
  }
  // The elements of a not in b.
  friend FixedBits operator-(const FixedBits& a, const FixedBits& b) {
    FixedBits r;
    for (std::size_t i = 0; i < W; ++i) r.w_[i] = a.w_[i] & ~b.w_[i];
    return r;
  }
  // A loop, not the defaulted comparison, which GCC 12 compiles to a call
  // of memcmp (5 % of the face count).
  friend bool operator==(const FixedBits& a, const FixedBits& b) {
    for (std::size_t i = 0; i < W; ++i)
      if (a.w_[i] != b.w_[i]) return false;
    return true;
  }

 private:
  static constexpr std::uint64_t bit(std::size_t i) { return std::uint64_t{1} << (i % 64); }
  std::array<std::uint64_t, W> w_{};
};

}  // namespace nvis
