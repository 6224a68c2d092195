#pragma once
// The arithmetic layer in one include: the kernels (Double, Filtered, Exact,
// Mpfr<bits>), the concept they satisfy, the library's Error, and the Budget
// that limits a computation.
#include "nvis/kernels/budget.hpp"
#include "nvis/kernels/error.hpp"
#include "nvis/kernels/kernel.hpp"
#include "nvis/kernels/kernels.hpp"
#include "nvis/kernels/mpfr.hpp"
