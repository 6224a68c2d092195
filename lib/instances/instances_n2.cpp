// The explicit instantiations of nvis/instances.hpp for n = 2.
#include "nvis/instances.hpp"

namespace nvis {

NVIS_VISIBILITY_INSTANCES_N(, 2)

}  // namespace nvis
