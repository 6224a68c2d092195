// Regressions found by the visibility generators of nvis-fuzz
// (fuzz/nvis_fuzz/check_visibility.hpp), reduced by hand.
#include <catch2/catch.hpp>

#include "nvis/kernels/kernels.hpp"
#include "nvis/visibility/visibility.hpp"
#include "test_visibility_scenes.hpp"

using namespace nvis;

namespace {

template <class K, std::size_t n>
Visibility answer_with(const vis_test::Pts<n>& a, const vis_test::Pts<n>& b,
                       const std::vector<vis_test::Pts<n>>& occ, BuildOptions o) {
  return visibility(build_visibility<K, n>(a, b, occ, o)).visibility;
}

// Every combination of the build options.
std::vector<BuildOptions> all_options() {
  std::vector<BuildOptions> out;
  for (int m = 0; m < 8; ++m) out.push_back({(m & 1) != 0, (m & 2) != 0, (m & 4) != 0});
  return out;
}

template <class K, std::size_t n>
void coplanar_occluders_block_nothing() {
  const auto A = vis_test::slab_face<n>(0, 1, 0), B = vis_test::slab_face<n>(0, 1, 1);
  const auto in_a = vis_test::slab_face<n>(-1, 2, 0), in_b = vis_test::slab_face<n>(-1, 2, 1);
  for (const BuildOptions& o : all_options()) {
    INFO("n = " << n << ", kernel " << K::name << ", cull " << o.cull << " skip_uncut " << o.skip_uncut
                << " prune " << o.prune);
    CHECK(answer_with<K, n>(A, B, {A}, o) == Visibility::Full);
    CHECK(answer_with<K, n>(A, B, {in_a}, o) == Visibility::Full);
    CHECK(answer_with<K, n>(A, B, {in_b, B}, o) == Visibility::Full);
  }
}

}  // namespace

// nvis-fuzz --seed 1 --dim 2 --visibility only, case 21: with cull off, an
// occluder lying in H_A (A itself, overlapping it) was given its planes and
// labelled every line through it occluded, so the answer was none instead of
// full and depended on the build options. O' (the occluder clipped to the
// wedge between H_A and H_B) is empty there and blocks nothing, whatever
// the options (blocker.hpp).
TEST_CASE("fuzz found: occluders in H_A or H_B block nothing with culling off") {
  coplanar_occluders_block_nothing<Exact, 2>();
  coplanar_occluders_block_nothing<Filtered, 2>();
  coplanar_occluders_block_nothing<Filtered, 3>();
}
