// libFuzzer target: the vec ops checks of nvis_fuzz/checks.hpp on decoded bytes.
#include "targets/target.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return nvis::fuzz::run_target<nvis::fuzz::kVecOps>(data, size);
}
