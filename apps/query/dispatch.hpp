#pragma once
// From the run-time choice of kernel and dimension to the compile-time
// template: f.template operator()<K, n>() for K in Double, Filtered, Exact
// and n in 2..5. Include it only in an op_*.cpp, which then instantiates its
// op for all 12 pairs.
#include <cstddef>
#include <string>

#include "nvis/kernels/error.hpp"
#include "nvis/kernels/kernels.hpp"
#include "query/answer.hpp"

namespace nvis::query {

template <class K, class F>
auto with_dimension(std::size_t n, F&& f) {
  switch (n) {
    case 2: return f.template operator()<K, 2>();
    case 3: return f.template operator()<K, 3>();
    case 4: return f.template operator()<K, 4>();
    case 5: return f.template operator()<K, 5>();
  }
  throw Error("point.dimension", "dimension " + std::to_string(n) + " is not in 2..5");
}

template <class F>
auto with_kernel_and_dimension(Kernel kernel, std::size_t n, F&& f) {
  switch (kernel) {
    case Kernel::Double: return with_dimension<nvis::Double>(n, f);
    case Kernel::Filtered: return with_dimension<nvis::Filtered>(n, f);
    case Kernel::Exact: break;
  }
  return with_dimension<nvis::Exact>(n, f);
}

}  // namespace nvis::query
