// libFuzzer target: the visibility checks of nvis_fuzz/check_visibility.hpp
// (scenes with occluders) on decoded bytes.
#include "targets/target.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return nvis::fuzz::run_target<nvis::fuzz::kVisibility>(data, size);
}
