// libFuzzer target: Double's minimal polytopes and split chains beside the
// certified ones, for crashes and hangs (run with -timeout).
#include "targets/target.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return nvis::fuzz::run_target<nvis::fuzz::kDoublePolytopes>(data, size);
}
