#pragma once
// The judging rule of every check: Exact is the judge, Filtered must equal
// it, Double is counted when it differs. `eval(KernelTag<K>{})` runs one
// kernel; `describe()` is called only on a failure.
#include <cstddef>
#include <string>

#include "nvis/kernels/kernels.hpp"
#include "nvis_fuzz/report.hpp"

namespace nvis::fuzz {

template <class K>
struct KernelTag {
  using type = K;
};

inline std::string to_string(Sign s) { return s == Sign::Positive ? "+" : (s == Sign::Negative ? "-" : "0"); }

template <std::size_t n>
std::string named(const char* check) {
  return std::string(check) + "/n" + std::to_string(n);
}

template <class Eval, class Describe>
void compare_signs(Report& rep, const std::string& check, Eval&& eval, Describe&& describe) {
  rep.ran(check);
  const Sign e = eval(KernelTag<Exact>{});
  const Sign f = eval(KernelTag<Filtered>{});
  if (f != e) rep.fail(check, "filtered " + to_string(f) + ", exact " + to_string(e) + " on " + describe());
  if (eval(KernelTag<Double>{}) != e) rep.double_disagrees(check);
}

}  // namespace nvis::fuzz
