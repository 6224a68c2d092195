// The explicit instantiations of nvis/instances.hpp for n = 4.
#include "nvis/instances.hpp"

namespace nvis {

NVIS_VISIBILITY_INSTANCES_N(, 4)

}  // namespace nvis
