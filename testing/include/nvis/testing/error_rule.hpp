#pragma once
// The rule of the nvis::Error that f throws, or "no error": tests of bad
// input assert the rule broken, not the message wording.
#include <string>

#include "nvis/kernels/error.hpp"

namespace nvis_test {

template <class F>
std::string rule_of(F&& f) {
  try {
    f();
  } catch (const nvis::Error& e) {
    return e.rule();
  }
  return "no error";
}

}  // namespace nvis_test
