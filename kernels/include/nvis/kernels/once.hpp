#pragma once
// A step run at most once, safely from several threads, without
// std::call_once: glibc's pthread_once makes a futex_wake system call after
// every first run, whether or not a thread waits. A Filtered split runs a
// first step on most vertices it makes (an enclosure re-derived, an exact
// value), and those system calls were a fifth of the n = 3 split
// (docs/history/benchmarks-2026-12.md, "Once, not std::call_once").
//
// A thread that finds the step running elsewhere yields until it is done:
// two threads meet on one vertex rarely, and the step (an exact evaluation
// or a small elimination) is short.
#include <atomic>
#include <cstdint>
#include <thread>

namespace nvis {

class Once {
 public:
  Once() = default;
  // A step already done elsewhere (a value given, not computed).
  explicit Once(bool done) : state_(done ? Done : Idle) {}

  bool done() const { return state_.load(std::memory_order_acquire) == Done; }

  // Runs f unless it ran; when f throws, a later call runs it again.
  template <class F>
  void run(F&& f) const {
    if (done()) return;
    std::uint8_t expected = Idle;
    if (state_.compare_exchange_strong(expected, Running, std::memory_order_acquire)) {
      try {
        f();
      } catch (...) {
        state_.store(Idle, std::memory_order_release);
        throw;
      }
      state_.store(Done, std::memory_order_release);
      return;
    }
    while (!done()) {
      if (state_.load(std::memory_order_acquire) == Idle) return run(f);
      std::this_thread::yield();
    }
  }

 private:
  enum : std::uint8_t { Idle, Running, Done };
  mutable std::atomic<std::uint8_t> state_{Idle};
};

}  // namespace nvis
