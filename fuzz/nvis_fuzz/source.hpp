#pragma once
// Where a fuzz case's decisions come from. The seeded driver draws them from
// a portable PRNG (splitmix64: the same stream on every platform and
// standard library); a libFuzzer target reads them from the fuzzer's bytes,
// so that its mutations and its minimizer act on the geometry directly. The
// generators and checks see only `below(n)`, whichever drives them.
#include <cstddef>
#include <cstdint>

namespace nvis::fuzz {

class Source {
 public:
  explicit Source(std::uint64_t seed) : state_(seed), bytes_(nullptr), size_(0) {}
  Source(const std::uint8_t* data, std::size_t size) : state_(0), bytes_(data), size_(size) {}

  // A value in [0, bound), bound >= 1. Bytes read as zero once the input is
  // used up, so every byte string decodes to some case.
  std::uint64_t below(std::uint64_t bound) {
    if (bound <= 1) return 0;
    return (bytes_ ? from_bytes(bound) : next()) % bound;
  }

  // A value in [lo, hi].
  std::int64_t between(std::int64_t lo, std::int64_t hi) {
    return lo + static_cast<std::int64_t>(below(static_cast<std::uint64_t>(hi - lo) + 1));
  }

  bool chance(unsigned one_in) { return below(one_in) == 0; }

  // True once a byte-driven source has no bytes left (never for a PRNG).
  bool exhausted() const { return bytes_ && pos_ >= size_; }

 private:
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }

  // As few bytes as the bound needs, so small choices cost one byte.
  std::uint64_t from_bytes(std::uint64_t bound) {
    std::uint64_t v = 0;
    for (std::uint64_t span = bound - 1; span > 0; span >>= 8) {
      v = (v << 8) | (pos_ < size_ ? bytes_[pos_] : 0u);
      ++pos_;
    }
    return v;
  }

  std::uint64_t state_;
  const std::uint8_t* bytes_;
  std::size_t size_, pos_ = 0;
};

}  // namespace nvis::fuzz
