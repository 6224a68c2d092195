#include "shadows/progress.hpp"

#include <unistd.h>

#include <cstdio>

namespace nvis::shadows {

namespace {

std::string format_duration(double seconds) {
  char buf[32];
  const long s = long(seconds + 0.5);
  if (s >= 3600)
    std::snprintf(buf, sizeof buf, "%ldh%02ldm", s / 3600, (s / 60) % 60);
  else
    std::snprintf(buf, sizeof buf, "%ldm%02lds", s / 60, s % 60);
  return buf;
}

}  // namespace

Progress::Progress(std::string label, std::uint64_t total, std::string unit)
    : label_(std::move(label)),
      unit_(std::move(unit)),
      total_(total),
      start_(Clock::now()),
      interactive_(isatty(fileno(stderr)) != 0) {}

Progress::~Progress() {
  finish();
}

void Progress::advance(std::uint64_t n) {
  const std::uint64_t done = done_.fetch_add(n) + n;
  const double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
  if (elapsed < 1.0) return;
  std::unique_lock lock(mutex_, std::try_to_lock);
  if (!lock || finished_ || elapsed - last_draw_ < (interactive_ ? 0.2 : 10.0)) return;
  last_draw_ = elapsed;
  draw(done, elapsed);
}

void Progress::finish() {
  std::lock_guard lock(mutex_);
  if (finished_) return;
  finished_ = true;
  if (!shown_) return;
  draw(done_.load(), std::chrono::duration<double>(Clock::now() - start_).count());
  if (interactive_) std::fputc('\n', stderr);
}

void Progress::draw(std::uint64_t done, double elapsed) {
  constexpr int width = 30;
  const double f = total_ ? double(done) / double(total_) : 1.0;
  std::string bar(width, ' ');
  for (int i = 0; i < int(f * width); ++i) bar[std::size_t(i)] = '=';
  const double rate = done / elapsed;
  const std::string eta = rate > 0 ? format_duration(double(total_ - done) / rate) : "?";
  std::fprintf(stderr, "%s%s [%s] %3.0f%% %.3g %s/s, elapsed %s, ETA %s%s", interactive_ ? "\r" : "",
               label_.c_str(), bar.c_str(), 100 * f, rate, unit_.c_str(), format_duration(elapsed).c_str(),
               eta.c_str(), interactive_ ? " " : "\n");
  std::fflush(stderr);
  shown_ = true;
}

}  // namespace nvis::shadows
