#pragma once
// Explicit instantiation declarations of the visibility entry points, for
// the three kernels and n = 2..5. Their definitions are compiled once per
// build tree, in the nvis_instances library (instances_n*.cpp beside this
// directory); a source that includes this header must link it, and then
// does not compile the builder, the decision, the region query, the
// serialization, the pre-pass, faces and minimal polytopes again. The
// tests, the fuzz driver, the CLI and the benchmarks each instantiated them
// in many objects, which was most of make test's compile time
// (docs/build-time.md). Not installed: the library
// stays header-only for its users. Include it before the headers whose
// templates call these functions.
#include <cstddef>
#include <string>
#include <vector>

#include "nvis/geometry/face.hpp"
#include "nvis/kernels/kernels.hpp"
#include "nvis/polytope/minimal_polytope.hpp"
#include "nvis/visibility/region/region.hpp"
#include "nvis/visibility/shaft/blocked.hpp"
#include "nvis/visibility/tree/serialize.hpp"
#include "nvis/visibility/visibility.hpp"
#include "nvis/visibility/witness/sampled.hpp"

// EXTERN is `extern` for the declarations and empty for the definitions.
#define NVIS_VISIBILITY_INSTANCES(EXTERN, K, n)                                                              \
  EXTERN template VisibilityStructure<K, n> build_visibility<K, n>(                                          \
      const std::vector<Point<n>>&, const std::vector<Point<n>>&, const std::vector<std::vector<Point<n>>>&, \
      BuildOptions);                                                                                         \
  EXTERN template VisibilityAnswer<n> visibility<K, n>(const VisibilityStructure<K, n>&, int);               \
  EXTERN template VisibilityAnswer<n> visibility<K, n>(const std::vector<Point<n>>&,                         \
                                                       const std::vector<Point<n>>&,                         \
                                                       const std::vector<std::vector<Point<n>>>&);           \
  EXTERN template VisibleRegion<n> visible_region<K, n>(const VisibilityStructure<K, n>&, const Point<n>&,   \
                                                        bool);                                               \
  EXTERN template std::string serialize_visibility<K, n>(const VisibilityStructure<K, n>&);                  \
  EXTERN template VisibilityStructure<K, n> deserialize_visibility<K, n>(const std::string&, bool);          \
  EXTERN template VisibilityStructure<K, n> visibility_input<K, n>(                                          \
      const std::vector<Point<n>>&, const std::vector<Point<n>>&, const std::vector<std::vector<Point<n>>>&, \
      BuildOptions);                                                                                         \
  EXTERN template bool occluded_has_measure<K, n>(const VisibilityStructure<K, n>&);                         \
  EXTERN template SampledWitnesses<n> sampled_witnesses<K, n>(                                               \
      const VisibilityStructure<K, n>&, const std::vector<std::vector<AdmittedBlocker<K, n>>>&,              \
      SampleBudget);                                                                                         \
  EXTERN template SampledWitnesses<n> sampled_witnesses<K, n>(const std::vector<Point<n>>&,                  \
                                                              const std::vector<Point<n>>&,                  \
                                                              const std::vector<std::vector<Point<n>>>&);    \
  EXTERN template Face<n> make_face<K, n>(const std::vector<Point<n>>&);                                     \
  EXTERN template MinimalPolytope<K, n> minimal_polytope<K, n>(const Face<n>&, const Face<n>&);

#define NVIS_VISIBILITY_INSTANCES_N(EXTERN, n)   \
  NVIS_VISIBILITY_INSTANCES(EXTERN, Double, n)   \
  NVIS_VISIBILITY_INSTANCES(EXTERN, Filtered, n) \
  NVIS_VISIBILITY_INSTANCES(EXTERN, Exact, n)

namespace nvis {

NVIS_VISIBILITY_INSTANCES_N(extern, 2)
NVIS_VISIBILITY_INSTANCES_N(extern, 3)
NVIS_VISIBILITY_INSTANCES_N(extern, 4)
NVIS_VISIBILITY_INSTANCES_N(extern, 5)

}  // namespace nvis
