#pragma once
// The Grassmann algebra of R^(n+1) (Sect. 2 of the paper) in one include:
// k-vectors with dimension and grade in the type, and their products.
#include "nvis/algebra/blades.hpp"
#include "nvis/algebra/kvector.hpp"
#include "nvis/algebra/products.hpp"
