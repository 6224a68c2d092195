// Hidden polygon-to-polygon queries, the case the Haumont-Makinen-Nirenstein
// anchor times separately (6.6 ms hidden against 4.3 ms visible): walls of
// many triangles between A and B whose answers are known by construction
// (testing/include/nvis/testing/walls.hpp). A tiled wall whose tiles share edges, a
// staggered one whose tiles overlap at different depths, and a wall of windows
// with wide plates behind them (the plates touch or overlap one another, so
// the tree must fuse a holed wall with a layer behind it); the same windows
// with narrow plates are `partial`, a scene whose visible lines the pre-pass's
// samples miss, so the lazy query finds them in its depth-first build. The
// lazy query and the tree's decision agree, in Filtered and Exact, and every
// witness passes the exact segment judge.
#include <catch2/catch.hpp>
#include <cstddef>
#include <optional>
#include <utility>
#include <vector>

#include "nvis/instances.hpp"
#include "nvis/kernels/kernels.hpp"
#include "nvis/testing/visibility_scenes.hpp"
#include "nvis/testing/walls.hpp"
#include "nvis/visibility/tree/lazy.hpp"
#include "nvis/visibility/visibility.hpp"

namespace {

using namespace nvis;

template <class K>
void check_answer(const std::vector<gen::Triangle>& occ, Visibility expected) {
  const auto a = gen::unit_square(0), b = gen::unit_square(1);
  const auto s = build_visibility<K, 3>(a, b, occ);
  const auto tree = visibility(s);
  const auto lazy = visibility<K, 3>(a, b, occ);
  CHECK(tree.visibility == expected);
  CHECK(lazy.visibility == expected);
  for (const auto& r : {tree, lazy}) {
    CHECK(r.visible.has_value() == (expected != Visibility::None));
    CHECK(r.occluded.has_value() == (expected != Visibility::Full));
    if (r.visible) CHECK(vis_test::judge<Exact, 3>(r.visible->a, r.visible->b, s.occluders) == 0);
    if (r.occluded) CHECK(vis_test::judge<Exact, 3>(r.occluded->a, r.occluded->b, s.occluders) == 1);
  }
}

}  // namespace

TEST_CASE("tiled walls whose tiles share edges hide B") {
  for (int g : {1, 2, 3, 5, 8}) {
    INFO("g = " << g);
    check_answer<Filtered>(gen::tiled_wall(g), Visibility::None);
  }
  check_answer<Exact>(gen::tiled_wall(3), Visibility::None);
}

TEST_CASE("staggered overlapping tiles hide B") {
  for (int g : {2, 3, 4, 6}) {
    INFO("g = " << g);
    check_answer<Filtered>(gen::staggered_wall(g, 0.125, std::uint64_t(g)), Visibility::None);
  }
  check_answer<Exact>(gen::staggered_wall(3, 0.125, 3), Visibility::None);
}

TEST_CASE("windows with wide plates behind them hide B, narrow plates do not") {
  for (int g : {2, 3, 4, 6}) {
    INFO("g = " << g);
    check_answer<Filtered>(gen::windowed_wall(g, 0.25), Visibility::None);
    check_answer<Filtered>(gen::windowed_wall(g, 1.5 / g / 6),
                           g == 2 ? Visibility::None : Visibility::Partial);
  }
  check_answer<Exact>(gen::windowed_wall(3, 1.5 / 3 / 6), Visibility::Partial);
}

// The scene the pre-pass misses: neither of its lines is visible, so the
// answer comes from the depth-first build, which stops at its first
// witnessed visible leaf, before the tree is finished.
TEST_CASE("the lazy query stops the build once its leaves settle a partial scene") {
  const auto a = gen::unit_square(0), b = gen::unit_square(1);
  const auto occ = gen::windowed_wall(3, 1.5 / 3 / 6);
  auto s = visibility_input<Filtered, 3>(a, b, occ);
  auto blockers = admitted_per_piece<Filtered, 3>(s, s.stats);
  REQUIRE_FALSE(sampled_witnesses<Filtered, 3>(s, blockers).visible);
  detail::EarlyLeaves<Filtered, 3> early{s, true, std::nullopt, std::nullopt, {}};
  CHECK_FALSE(build_tree_until<Filtered, 3>(s, std::move(blockers), early));
  const auto full = build_visibility<Filtered, 3>(a, b, occ);
  CHECK(s.stats.inner_nodes < full.stats.inner_nodes);
  REQUIRE(early.visible);
  REQUIRE(early.occluded_line);
  CHECK(vis_test::judge<Exact, 3>(early.visible->a, early.visible->b, full.occluders) == 0);
  CHECK(vis_test::judge<Exact, 3>(early.occluded_line->a, early.occluded_line->b, full.occluders) == 1);
}

// The tree does not depend on the order its leaves are grown in: the plane
// classes are settled in the blockers' order, not in the walk's. A lazy tree
// grown first where the lines through a few points of B reach (in the
// order of those queries), then finished, is the depth-first build's tree,
// count for count. (This replaces the inner node counts of the
// breadth-first build of 2942bef, 48, 186 and 240, which were pinned here:
// they said that the walk changed nothing only as long as nothing else
// changed the trees.)
TEST_CASE("the tree does not depend on the order its leaves are grown in") {
  const auto a = gen::unit_square(0), b = gen::unit_square(1);
  gen::Rng rng(7);
  for (int g : {2, 3, 4}) {
    INFO("g = " << g);
    const auto occ = gen::windowed_wall(g, 1.5 / g / 6);
    const auto whole = build_visibility<Filtered, 3>(a, b, occ);
    LazyVisibility<Filtered, 3> lazy(a, b, occ);
    for (int k = 0; k < 3; ++k)
      lazy.expand_near(Point<3>{gen::uniform(rng, 0, 1), gen::uniform(rng, 0, 1), 1});
    const std::size_t grown = lazy.stats().inner_nodes;
    CHECK(grown > 0);
    CHECK(grown < whole.stats.inner_nodes);  // the queries' walk, not the build's
    lazy.finish();
    const BuildStats s = lazy.stats();
    CHECK(s.inner_nodes == whole.stats.inner_nodes);
    CHECK(s.visible_leaves == whole.stats.visible_leaves);
    CHECK(s.occluded_leaves == whole.stats.occluded_leaves);
    CHECK(s.empty_leaves == whole.stats.empty_leaves);
    CHECK(lazy.structure().planes.size() == whole.planes.size());
  }
}
