// libFuzzer target: `nvis query` input lines. The first byte picks the
// default kernel, the rest is the line; answer_line must answer every line
// (an error answer for a bad one), never crash, throw or hang.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>

#include "query/answer.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  static constexpr nvis::query::Kernel kKernels[] = {
      nvis::query::Kernel::Double, nvis::query::Kernel::Filtered, nvis::query::Kernel::Exact};
  const std::string line(reinterpret_cast<const char*>(data + 1), size - 1);
  const std::string answer = nvis::query::answer_line(line, kKernels[data[0] % 3]);
  if (answer.empty() || answer.front() != '{' || answer.find('\n') != std::string::npos) {
    std::fprintf(stderr, "answer is not one JSON object line: %s\n", answer.c_str());
    __builtin_trap();
  }
  return 0;
}
