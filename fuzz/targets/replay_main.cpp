// A standalone main for the libFuzzer targets: runs each file named on the
// command line through the target once, with the normal toolchain (no
// sanitizers, no fuzzer runtime), and prints its CPU time. It reproduces
// an artifact at Release speed (docs/fuzzing.md, "Replaying an input").
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <iterator>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace {

double cpu_seconds() {
  return static_cast<double>(std::clock()) / CLOCKS_PER_SEC;
}

int replay(const char* path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    std::fprintf(stderr, "replay: cannot read %s\n", path);
    return 1;
  }
  std::vector<std::uint8_t> bytes{std::istreambuf_iterator<char>(in), {}};
  const double start = cpu_seconds();
  LLVMFuzzerTestOneInput(bytes.data(), bytes.size());
  std::printf("%s: %zu bytes, %.3f s CPU\n", path, bytes.size(), cpu_seconds() - start);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s INPUT...\n", argv[0]);
    return 2;
  }
  int status = 0;
  for (int i = 1; i < argc; ++i) status |= replay(argv[i]);
  return status;
}
