#pragma once
// A bit matrix stored as rows of 64-bit words in one allocation, and the word
// operations the adjacency tests need. Bits past a row's width are zero, so
// word-wise AND and popcount need no mask.
#include <bit>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace nvis {

// Bit count without a library call: std::popcount compiles to one (libgcc's
// __popcountdi2) unless the target has a popcount instruction, and the
// adjacency test calls it per pair.
constexpr std::size_t popcount64(std::uint64_t x) {
  x = x - ((x >> 1) & 0x5555555555555555ull);
  x = (x & 0x3333333333333333ull) + ((x >> 2) & 0x3333333333333333ull);
  x = (x + (x >> 4)) & 0x0F0F0F0F0F0F0F0Full;
  return static_cast<std::size_t>((x * 0x0101010101010101ull) >> 56);
}

constexpr std::size_t countr_zero64(std::uint64_t x) {
  return static_cast<std::size_t>(std::countr_zero(x));
}

class BitRows {
 public:
  BitRows(std::size_t rows, std::size_t width)
      : rows_(rows), words_((width + 63) / 64), w_(rows * words_, 0) {}
  std::size_t rows() const { return rows_; }
  void set(std::size_t r, std::size_t bit) { w_[r * words_ + bit / 64] |= std::uint64_t{1} << (bit % 64); }
  const std::uint64_t* row(std::size_t r) const { return w_.data() + r * words_; }
  std::size_t words() const { return words_; }

 private:
  std::size_t rows_;
  std::size_t words_;
  std::vector<std::uint64_t> w_;
};

}  // namespace nvis
