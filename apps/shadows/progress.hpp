#pragma once
// A progress bar with rate and ETA on stderr, for long runs: silent for the
// first second, then redrawn at most 5 times a second. advance() may be
// called from many threads.
#include <atomic>
#include <chrono>
#include <cstdint>
#include <mutex>
#include <string>

namespace nvis::shadows {

class Progress {
 public:
  Progress(std::string label, std::uint64_t total, std::string unit);
  ~Progress();
  void advance(std::uint64_t n = 1);
  // Prints the final state (if anything was shown) and ends the line.
  void finish();

 private:
  using Clock = std::chrono::steady_clock;
  void draw(std::uint64_t done, double elapsed);

  std::string label_, unit_;
  std::uint64_t total_;
  std::atomic<std::uint64_t> done_{0};
  Clock::time_point start_;
  std::mutex mutex_;
  double last_draw_ = 0;
  bool shown_ = false, finished_ = false;
  // A terminal gets one line redrawn 5 times a second; a log file or a
  // pipe gets a new line every 10 s instead of thousands of redraws.
  bool interactive_ = false;
};

}  // namespace nvis::shadows
