// The explicit instantiations of nvis/instances.hpp for n = 3.
#include "nvis/instances.hpp"

namespace nvis {

NVIS_VISIBILITY_INSTANCES_N(, 3)

}  // namespace nvis
