#pragma once
// The (light, receiver) pairs of the exact method (seed paper, Sect. 5.2.1)
// and their inputs: a pair has a non-empty shaft when some vertex of the
// receiver lies strictly on a side the light emits towards (decided with
// exact predicates); its candidate occluders are the faces whose boxes meet
// the box of light and receiver, found through the OccluderIndex, less those
// that a supporting plane of the shaft separates from it (shaft_planes.hpp).
#include <array>
#include <cstdint>
#include <vector>

#include "shadows/occluder_index.hpp"
#include "shadows/scene/scene.hpp"

namespace nvis::shadows {

using Points3 = std::vector<std::array<double, 3>>;

bool shaft_nonempty(const scene::AreaLight& light, const scene::Polygon& receiver);

Points3 points_of(const scene::Polygon& p);

// The candidate occluders of (light, receiver), the receiver left out.
std::vector<Points3> candidate_occluders(const scene::Scene& s, const OccluderIndex& index, std::size_t light,
                                         std::size_t receiver);

}  // namespace nvis::shadows
