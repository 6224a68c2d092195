#pragma once
// The exact value behind a Filtered vector, computed on first demand from a
// recipe (the inputs, or the parents of a construction) and cached; the
// recipe is dropped after use so that a long chain of constructions does not
// keep its whole history alive (CGAL Epeck's lazy-exact scheme, with the
// interval kept beside it in the vector itself).
//
// A combine's recipe is its three parents, held directly rather than in a
// std::function: the closure of three shared pointers does not fit
// std::function's small buffer, so it cost a second allocation per
// constructed vertex. A vertex made by a split also keeps the hyperplanes it
// lies on (support.hpp), from which a tight enclosure can be re-derived
// without the exact value (null_vector.hpp).
//
// The exact value with its enclosure, and the re-derived enclosure, are
// allocated only once made: most vertices of a Filtered split never need
// either, and holding them inline (15 mpz_init/clear and 720 bytes per
// vertex at n = 5) was, with two smaller costs, half of that split
// (docs/history/benchmarks-2026-12.md, "Lazy edges"). Both are made once by
// Once (once.hpp), not std::call_once, whose system call per first run was a
// fifth of the n = 3 split.
#include <array>
#include <functional>
#include <memory>
#include <new>
#include <utility>

#include "nvis/kernels/exact_enclosure.hpp"
#include "nvis/kernels/exact_vector.hpp"
#include "nvis/kernels/null_vector.hpp"
#include "nvis/kernels/once.hpp"
#include "nvis/kernels/support.hpp"

namespace nvis {

template <std::size_t D>
class LazyExact {
 public:
  using Parent = std::shared_ptr<const LazyExact>;

  explicit LazyExact(std::function<ExactVector<D>()> recipe) : recipe_(std::move(recipe)) {}
  explicit LazyExact(ExactVector<D> value) : evaluated_(true), value_(make_value(std::move(value))) {}
  // combine(h, r1, r2) = (h.r1) r2 - (h.r2) r1, on the ray described by `support` (may be empty).
  LazyExact(Parent h, Parent r1, Parent r2, Support<D> support)
      : parents_{std::move(h), std::move(r1), std::move(r2)}, support_(std::move(support)) {}

  const ExactVector<D>& get() const {
    evaluated_.run([this] { evaluate(); });
    return value_->exact;
  }

  bool evaluated() const { return evaluated_.done(); }

  // The tight enclosure of the exact value; only once evaluated().
  const std::array<Interval, D>& tight() const { return value_->tight; }

  // The enclosure re-derived from the support; only once sharpened().
  bool sharpened() const { return sharpened_.done() && sharp_; }
  const std::array<Interval, D>& sharp() const { return *sharp_; }

  // Re-derive the enclosure from the support, once; true when this call
  // made one (so a sign worth retrying).
  bool sharpen() const {
    if (!support_ || sharpened_.done()) return false;
    bool made = false;
    sharpened_.run([this, &made] {
      if (const auto x = null_vector<D>(support_)) {
        sharp_ = std::make_unique<const std::array<Interval, D>>(*x);
        made = true;
      }
    });
    return made;
  }

 private:
  struct Value {
    ExactVector<D> exact;
    std::array<Interval, D> tight;
  };

  static std::unique_ptr<const Value> make_value(ExactVector<D> e) {
    const auto tight = enclosure<D>(e);
    return std::make_unique<const Value>(Value{std::move(e), tight});
  }

  void evaluate() const {
    value_ = make_value(
        recipe_ ? recipe_() : exact_combine<D>(parents_[0]->get(), parents_[1]->get(), parents_[2]->get()));
    recipe_ = nullptr;
    for (auto& p : parents_) p.reset();
  }

  // value_ made; sharp_ tried (null when the support gave none).
  Once evaluated_, sharpened_;
  mutable std::function<ExactVector<D>()> recipe_;
  mutable std::array<Parent, 3> parents_;
  Support<D> support_;
  mutable std::unique_ptr<const Value> value_;
  mutable std::unique_ptr<const std::array<Interval, D>> sharp_;
};

// The nodes of one split's cut vertices in one allocation: a split makes
// up to p (N - p) of them at once (docs/polytopes.md), and a heap node each
// (144 bytes, past glibc's fast bins) was a share of the allocator's 17 %
// of the n = 3 Filtered split (docs/history/benchmarks-2026-12.md, "Once,
// not std::call_once"). Each vertex holds the block through an aliasing
// shared_ptr, so the block lives while any of its vertices does; the cut
// vertices lie on h, in both parts of the split, so they mostly die
// together.
template <std::size_t D>
class LazyExactBlock {
 public:
  explicit LazyExactBlock(std::size_t capacity) : nodes_(alloc().allocate(capacity)), capacity_(capacity) {}
  LazyExactBlock(const LazyExactBlock&) = delete;
  LazyExactBlock& operator=(const LazyExactBlock&) = delete;
  ~LazyExactBlock() {
    for (std::size_t i = 0; i < size_; ++i) nodes_[i].~LazyExact<D>();
    alloc().deallocate(nodes_, capacity_);
  }

  // A node made in place; at most `capacity` of them.
  template <class... Args>
  const LazyExact<D>* emplace(Args&&... args) {
    return ::new (static_cast<void*>(nodes_ + size_++)) LazyExact<D>(std::forward<Args>(args)...);
  }

 private:
  static std::allocator<LazyExact<D>> alloc() { return {}; }

  LazyExact<D>* nodes_;
  std::size_t capacity_, size_ = 0;
};

}  // namespace nvis
