#include "shadows/exact_method.hpp"

#include "nvis/kernels/error.hpp"

namespace nvis::shadows {

ExactMethod make_exact_method(const scene::Scene&, const ExactOptions&) {
  throw Error("shadows.exact_unavailable",
              "--method exact is not available yet: it needs the exact from-point visibility query of issue 5 "
              "(visible_region), which is not implemented; use --method sampled");
}

}  // namespace nvis::shadows
