#pragma once
// Little-endian byte encoding for the structure's file format
// (serialize.hpp), independent of the host's byte order, and the FNV-1a
// 64-bit checksum that guards it. Reading past the end is an Error
// (serialization.damaged), never undefined behaviour.
#include <bit>
#include <cstddef>
#include <cstdint>
#include <string>

#include "nvis/kernels/error.hpp"

namespace nvis::bytes {

// 64-bit FNV-1a, fed byte by byte or a little-endian word at a time.
class Fnv1a {
 public:
  static constexpr std::uint64_t standard_basis = 14695981039346656037ull;
  explicit Fnv1a(std::uint64_t basis = standard_basis) : h_(basis) {}
  void byte(unsigned char b) {
    h_ ^= b;
    h_ *= 1099511628211ull;
  }
  void word(std::uint64_t w) {
    for (int i = 0; i < 8; ++i) byte(static_cast<unsigned char>(w >> (8 * i)));
  }
  std::uint64_t value() const { return h_; }

 private:
  std::uint64_t h_;
};

// The checksum of the structure and cache files. Its basis lacks the last
// digit of FNV's standard one; it is kept, since every stored file carries
// checksums made with it.
inline std::uint64_t fnv1a(const char* p, std::size_t size) {
  Fnv1a h(1469598103934665603ull);
  for (std::size_t i = 0; i < size; ++i) h.byte(static_cast<unsigned char>(p[i]));
  return h.value();
}

class Writer {
 public:
  void u8(std::uint8_t v) { out_.push_back(static_cast<char>(v)); }
  void u32(std::uint32_t v) { put(v, 4); }
  void u64(std::uint64_t v) { put(v, 8); }
  void f64(double v) { u64(std::bit_cast<std::uint64_t>(v)); }
  void raw(const std::string& s) { out_ += s; }
  const std::string& data() const { return out_; }

 private:
  void put(std::uint64_t v, int size) {
    for (int i = 0; i < size; ++i) out_.push_back(static_cast<char>((v >> (8 * i)) & 0xff));
  }
  std::string out_;
};

class Reader {
 public:
  Reader(const std::string& data, std::size_t begin, std::size_t end) : d_(data), pos_(begin), end_(end) {}
  std::uint8_t u8() { return static_cast<std::uint8_t>(get(1)); }
  std::uint32_t u32() { return static_cast<std::uint32_t>(get(4)); }
  std::uint64_t u64() { return get(8); }
  double f64() { return std::bit_cast<double>(u64()); }
  std::string raw(std::size_t size) {
    if (end_ - pos_ < size) damaged("it ends early");
    pos_ += size;
    return d_.substr(pos_ - size, size);
  }
  // A count of items of at least `item_bytes` each, bounded by what is left.
  std::uint32_t count(std::size_t item_bytes) {
    const std::uint32_t c = u32();
    if (item_bytes > 0 && c > (end_ - pos_) / item_bytes) damaged("a count exceeds the file's length");
    return c;
  }
  bool at_end() const { return pos_ == end_; }
  [[noreturn]] static void damaged(const std::string& what) {
    throw Error("serialization.damaged", "the visibility file is damaged: " + what);
  }

 private:
  std::uint64_t get(int size) {
    if (end_ - pos_ < static_cast<std::size_t>(size)) damaged("it ends early");
    std::uint64_t v = 0;
    for (int i = 0; i < size; ++i)
      v |= static_cast<std::uint64_t>(static_cast<unsigned char>(d_[pos_ + i])) << (8 * i);
    pos_ += static_cast<std::size_t>(size);
    return v;
  }
  const std::string& d_;
  std::size_t pos_, end_;
};

}  // namespace nvis::bytes
