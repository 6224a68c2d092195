#pragma once
// A budget for a computation that may run long: a limit on the CPU time of
// the thread that runs it, on a count of its steps ("work"), or both. The
// library's long loops (the double description, the split, the face
// lattice, the BSP insertions, the witness searches, face construction)
// charge the budget of the calling thread as they go, and the charge that
// passes a limit throws nvis::Error with rule "limit.exceeded". The
// computation then unwinds like any other failure: what it was building is
// destroyed, and an object it was given to grow (a VisibilityStructure in
// build_tree, a lazy tree) is left valid to destroy but unfinished in ways
// it cannot tell: discard it.
//
//   nvis::Budget budget;
//   budget.limit_cpu_seconds(0.5).limit_work(1'000'000);
//   nvis::BudgetScope scope(budget);      // this thread, until scope ends
//   auto v = nvis::visibility<nvis::Filtered, 3>(a, b, occluders);
//
// Why a thread_local budget rather than a parameter: the loops are
// templates many calls below the entry points (a `visible` query reaches
// the double description through the shaft, the minimal polytope and the
// hull), and a parameter through every one of them would change each
// signature for a concern only the caller has. The current budget belongs
// to its thread: threads never share one, so there is nothing to
// synchronize, and work run on other threads (the renderer's TBB pool) is
// charged only to a scope installed on that thread. A Budget object must
// not be installed on two threads at once.
//
// Work units are deterministic: the same call with the same kernel on the
// same input charges the same count on every run and machine, so a work
// limit gives reproducible refusals (the CPU-time limit cannot). A unit is
// roughly one elementary step (one pair tested for adjacency, one vertex of
// a cone being split, one candidate line tested); its scale is not time.
//
// Cost: a charge adds to a counter and compares; with a CPU-time limit it
// also reads the steady clock, and every half millisecond the thread's CPU
// clock. A limit is therefore noticed at the first charge after it
// passes, and the library charges at least every millisecond or so of its
// work (a row of a double description step's pair tests, 64 of its signs,
// a split, a face of the lattice, a BSP insertion, a candidate line).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <ctime>
#include <limits>
#include <optional>
#include <string>

#include "nvis/kernels/error.hpp"

namespace nvis {

// The CPU time the calling thread has used, as a std::chrono clock: a
// query's limit counts what it computes, not what other processes on a
// loaded machine take from it.
struct ThreadCpuClock {
  using duration = std::chrono::nanoseconds;
  using rep = duration::rep;
  using period = duration::period;
  using time_point = std::chrono::time_point<ThreadCpuClock>;
  static constexpr bool is_steady = true;

  static time_point now() noexcept {
#ifdef CLOCK_THREAD_CPUTIME_ID
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return time_point(std::chrono::seconds(t.tv_sec) + std::chrono::nanoseconds(t.tv_nsec));
#else
    // Without a thread clock the process's CPU time is the nearest bound.
    return time_point(std::chrono::duration_cast<duration>(
        std::chrono::duration<double>(static_cast<double>(std::clock()) / CLOCKS_PER_SEC)));
#endif
  }
};

class Budget {
 public:
  // A CPU-time limit beyond this is no limit: no computation reaches it, and
  // it keeps the deadline within the clock's range.
  static constexpr double max_seconds = 1e9;

  // Unlimited until a limit is set: it only counts.
  Budget() = default;

  // At most `seconds` of the thread's CPU time, counted from when the budget
  // is first installed (BudgetScope): set it before. Throws
  // Error("limit.invalid") unless seconds is a positive finite number.
  Budget& limit_cpu_seconds(double seconds) {
    if (!(seconds > 0) || !std::isfinite(seconds))
      throw Error("limit.invalid", "a CPU-time limit must be a positive finite number of seconds");
    seconds_ = std::min(seconds, max_seconds);
    // Written now, in the caller's rounding mode: the message may be made
    // under an interval filter's RoundingGuard, where printf rounds upward.
    char text[32];
    std::snprintf(text, sizeof text, "%g", *seconds_);
    seconds_text_ = text;
    return *this;
  }

  // At most `units` units of work (units > 0, else Error("limit.invalid")).
  Budget& limit_work(std::uint64_t units) {
    if (units == 0) throw Error("limit.invalid", "a work limit must be a positive number of units");
    work_limit_ = units;
    return *this;
  }

  std::optional<double> cpu_seconds_limit() const { return seconds_; }
  std::optional<std::uint64_t> work_limit() const { return work_limit_; }
  std::uint64_t work() const { return work_; }

  // Counts `units` of work; throws Error("limit.exceeded") once a limit is
  // passed. It runs in the library's inner loops: a sum, a compare and,
  // with a CPU-time limit, a read of the steady clock (vDSO, tens of ns).
  void charge(std::uint64_t units) {
    work_ = units > never - work_ ? never : work_ + units;
    if ((work_limit_ && work_ > *work_limit_) ||
        (deadline_ && std::chrono::steady_clock::now() >= next_read_))
      check();
  }

  // Starts the CPU-time clock if it has not started (BudgetScope does).
  void start() {
    if (seconds_ && !deadline_) {
      deadline_ = ThreadCpuClock::now() + std::chrono::duration_cast<ThreadCpuClock::duration>(
                                              std::chrono::duration<double>(*seconds_));
      next_read_ = std::chrono::steady_clock::now() + read_period;
    }
  }

 private:
  // The thread's CPU clock is a system call (about a microsecond), so it is
  // read only every read_period of wall time: the steady clock triggers it.
  // Work units could not, their cost varies a hundredfold (an adjacency
  // test against an exact sign of a double description's step).
  void check() {
    if (work_limit_ && work_ > *work_limit_)
      throw Error("limit.exceeded",
                  "the computation passed its limit of " + std::to_string(*work_limit_) + " work units");
    if (ThreadCpuClock::now() >= *deadline_)
      throw Error("limit.exceeded",
                  "the computation passed its limit of " + seconds_text_ + " s of CPU time");
    next_read_ = std::chrono::steady_clock::now() + read_period;
  }

  static constexpr std::uint64_t never = std::numeric_limits<std::uint64_t>::max();
  static constexpr std::chrono::microseconds read_period{500};

  std::optional<double> seconds_;
  std::string seconds_text_;
  std::optional<std::uint64_t> work_limit_;
  std::optional<ThreadCpuClock::time_point> deadline_;
  std::chrono::steady_clock::time_point next_read_{};
  std::uint64_t work_ = 0;
};

class BudgetScope;

namespace detail {

// The innermost scope of this thread (nullptr: no budget, no checks).
inline thread_local BudgetScope* current_budget_scope = nullptr;

}  // namespace detail

// Installs `budget` as the calling thread's current budget until the scope
// ends. Scopes nest: a charge counts against every enclosing scope's
// budget, so an inner limit cannot lift an outer one.
class BudgetScope {
 public:
  explicit BudgetScope(Budget& budget) : budget_(budget), outer_(detail::current_budget_scope) {
    budget_.start();
    detail::current_budget_scope = this;
  }
  ~BudgetScope() { detail::current_budget_scope = outer_; }
  BudgetScope(const BudgetScope&) = delete;
  BudgetScope& operator=(const BudgetScope&) = delete;

  Budget& budget() const { return budget_; }
  BudgetScope* outer() const { return outer_; }

 private:
  Budget& budget_;
  BudgetScope* outer_;
};

// Charges `units` of work to the calling thread's budgets, if it has any;
// throws Error("limit.exceeded") when one is passed. The library's loops
// call it; a caller with its own long loop may too.
inline void charge_budget(std::uint64_t units = 1) {
  for (BudgetScope* s = detail::current_budget_scope; s; s = s->outer()) s->budget().charge(units);
}

}  // namespace nvis
