#pragma once
// The whole library in one include; each layer also has its own
// (nvis/kernels.hpp, nvis/algebra.hpp, nvis/geometry.hpp, nvis/polytope.hpp,
// nvis/visibility.hpp).
#include "nvis/algebra.hpp"
#include "nvis/geometry.hpp"
#include "nvis/kernels.hpp"
#include "nvis/polytope.hpp"
#include "nvis/visibility.hpp"
