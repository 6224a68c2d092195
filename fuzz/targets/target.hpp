#pragma once
// The body of every libFuzzer target: the first byte picks the dimension,
// the rest drive the generators; the first failure traps, so the fuzzer keeps
// the input and its minimizer can reduce it.
#include <cstddef>
#include <cstdint>

#include "nvis_fuzz/checks.hpp"

namespace nvis::fuzz {

template <unsigned Families>
int run_target(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  Source src(data + 1, size - 1);
  Report rep;
  rep.abort_on_failure(true);
  run_case<Families>(2 + data[0] % 4, src, rep, Families);
  return 0;
}

}  // namespace nvis::fuzz
