#pragma once
// The exact value behind a Filtered vector, computed on first demand from a
// recipe (the inputs, or the parents of a construction) and cached; the
// recipe is dropped after use so that a long chain of constructions does not
// keep its whole history alive (CGAL Epeck's lazy-exact scheme, with the
// interval kept beside it in the vector itself).
#include <functional>
#include <memory>
#include <atomic>
#include <mutex>

#include "nvis/kernels/exact_enclosure.hpp"
#include "nvis/kernels/exact_vector.hpp"

namespace nvis {

template <std::size_t D>
class LazyExact {
 public:
  explicit LazyExact(std::function<ExactVector<D>()> recipe) : recipe_(std::move(recipe)) {}
  explicit LazyExact(ExactVector<D> value) : value_(std::move(value)), tight_(enclosure<D>(value_)), ready_(true) {}

  const ExactVector<D>& get() const {
    if (!ready_) {
      std::call_once(once_, [this] {
        value_ = recipe_();
        tight_ = enclosure<D>(value_);
        recipe_ = nullptr;
        ready_ = true;
      });
    }
    return value_;
  }

  bool evaluated() const { return ready_; }

  // The tight enclosure of the exact value; only once evaluated().
  const std::array<Interval, D>& tight() const { return tight_; }

 private:
  mutable std::once_flag once_;
  mutable std::function<ExactVector<D>()> recipe_;
  mutable ExactVector<D> value_;
  mutable std::array<Interval, D> tight_;
  mutable std::atomic<bool> ready_{false};
};

}  // namespace nvis
