#pragma once
// Visibility in one include (Sect. 5 of the paper): between two faces among
// occluders (visibility/visibility.hpp), the part of a face seen from a
// point (region/), and the line-space BSP tree behind both, built whole or
// lazily, collapsed, located and stored (tree/).
#include "nvis/visibility/region/region.hpp"
#include "nvis/visibility/tree/build.hpp"
#include "nvis/visibility/tree/collapse.hpp"
#include "nvis/visibility/tree/lazy.hpp"
#include "nvis/visibility/tree/locate.hpp"
#include "nvis/visibility/tree/serialize.hpp"
#include "nvis/visibility/visibility.hpp"
