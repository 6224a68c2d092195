#pragma once
// A visibility structure built only as far as its from-point queries
// reach. Its tree starts as one pending leaf per shaft piece (bsp.hpp), and
// a query that meets a pending leaf inserts the leaf's next blocker there
// (BspBuilder::advance) before it walks on, so after the queries of a set
// of points the tree holds every cell that lines through those points
// cross, and nothing else. A renderer asks from the points its pixels see
// (seed paper, Sect. 5.2.1); the cells no pixel's lines reach are never
// split. Each leaf takes the blockers in the order the whole build gives
// them, so a lazy tree is a part of the tree build_visibility() makes, and
// finish() grows it into all of it.
//
// The tree grows from one thread at a time. A query without growth
// (query().query_near) may meet pending leaves; it subtracts their
// blockers itself (region.hpp), so it answers the same as the whole tree.
// seal() ends the growth: the builder's state is dropped and the subtrees
// that decide nothing are collapsed (collapse.hpp).
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "nvis/visibility/region/region.hpp"
#include "nvis/visibility/tree/build.hpp"
#include "nvis/visibility/tree/collapse.hpp"

namespace nvis {

template <class K, std::size_t n>
class LazyVisibility {
 public:
  // `keep_cells` false: a leaf's cell is freed once it is done, as a
  // renderer needs only planes and labels.
  LazyVisibility(const std::vector<Point<n>>& a, const std::vector<Point<n>>& b,
                 const std::vector<std::vector<Point<n>>>& occluders, BuildOptions options = {},
                 bool keep_cells = true)
      : s_(visibility_input<K, n>(a, b, occluders, options)),
        builder_(std::make_unique<detail::BspBuilder<K, n>>(s_)),
        keep_cells_(keep_cells) {
    builder_->drop_done_cells(!keep_cells);
    builder_->start({});
    query_.emplace(s_);
  }
  LazyVisibility(const LazyVisibility&) = delete;
  LazyVisibility& operator=(const LazyVisibility&) = delete;

  // The part of A seen from p (RegionQuery::query_near), after growing the
  // tree wherever the query's walk met a pending leaf.
  // A sealed tree does not grow: the query runs as query() would.
  VisibleRegion<n> expand_near(const Point<n>& p) {
    if (!builder_) return query_->query_near(p);
    const typename RegionQuery<K, n>::Expand grow = [this](std::uint32_t id) {
      builder_->advance(id);
      query_->sync();
    };
    return query_->query_near(p, &grow);
  }

  // Grows the whole tree: every pending leaf takes its blockers.
  void finish() {
    if (!builder_) return;
    for (std::uint32_t id = 0; id < s_.nodes.size(); ++id)
      while (s_.is_pending(id)) builder_->advance(id);
    s_.pending.clear();
    s_.blockers.clear();
    query_->sync();
  }

  // Ends the growth; the pending leaves' blockers stay for the queries.
  // Without keep_cells the pending leaves' cells go too: only growth needs
  // them, and they were most of a renderer's memory (lion scene, 800 x 600,
  // the leaves no pixel's lines reach: peak 16,365 -> 3,606 MiB).
  void seal() {
    builder_.reset();
    collapse_uniform_subtrees(s_);
    if (!keep_cells_) std::vector<std::optional<LineCone<K, n>>>().swap(s_.cells);
    if (s_.stats.pending_leaves == 0) {
      s_.pending.clear();
      s_.blockers.clear();
    }
    query_.reset();
    query_.emplace(s_);
  }

  const VisibilityStructure<K, n>& structure() const { return s_; }
  const RegionQuery<K, n>& query() const { return *query_; }

  // The structure's counts as the tree is now.
  BuildStats stats() {
    count_nodes(s_);
    return s_.stats;
  }

 private:
  VisibilityStructure<K, n> s_;
  std::unique_ptr<detail::BspBuilder<K, n>> builder_;
  std::optional<RegionQuery<K, n>> query_;
  bool keep_cells_ = true;
};

}  // namespace nvis
