// The explicit instantiations of nvis/instances.hpp for n = 5.
#include "nvis/instances.hpp"

namespace nvis {

NVIS_VISIBILITY_INSTANCES_N(, 5)

}  // namespace nvis
