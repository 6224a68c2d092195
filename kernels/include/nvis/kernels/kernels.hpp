#pragma once
// The arithmetic kernels behind one interface, the concept Kernel
// (kernel.hpp), which each kernel's header asserts it satisfies.
// Double and Mpfr<bits> may be wrong; Filtered and Exact never are, and
// always agree (docs/kernels.md).
#include "nvis/kernels/exact.hpp"
#include "nvis/kernels/filtered.hpp"
#include "nvis/kernels/floating_kernel.hpp"
