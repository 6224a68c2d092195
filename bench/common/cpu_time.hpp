#pragma once
// CPU-time measurement for the benchmark programs that print their own
// tables (bench_visibility, bench_hidden): per-call medians over batches,
// and a child process under a CPU and memory limit, so that a configuration
// that would take too long is reported instead of hanging the run.
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <ctime>
#include <exception>
#include <new>
#include <optional>
#include <string>
#include <vector>

namespace nvis::bench {

// CPU time of this process, in seconds (the sweep runs single-threaded in
// its child, so this is the configuration's own work).
inline double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

inline double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[v.size() / 2];
}

// The CPU time of one call of f: batches of r calls, r doubled until a batch
// takes 50 ms (this machine's CPU clock advances in steps of a few ms), then
// the median over up to 5 batches; no more batches once `spend` seconds
// are used. `runs` gets the number of calls.
template <class F>
double cpu_per_call(F f, double spend, std::size_t& runs) {
  const double start = cpu_seconds();
  std::size_t r = 1;
  std::vector<double> per_call;
  runs = 0;
  while (per_call.size() < 5) {
    const double t0 = cpu_seconds();
    for (std::size_t i = 0; i < r; ++i) f();
    const double t = cpu_seconds() - t0;
    runs += r;
    if (t >= 0.05 || cpu_seconds() - start >= spend) per_call.push_back(t / static_cast<double>(r));
    if (t < 0.05 && per_call.empty()) r *= 2;
    if (cpu_seconds() - start >= spend) break;
  }
  return median(per_call);
}

inline std::string time_text(double seconds) {
  char buf[32];
  // Thresholds just below 1 s and 1 ms, so that 999.7 us prints as 1 ms,
  // not as "1e+03 us".
  if (seconds >= 0.9995)
    std::snprintf(buf, sizeof buf, "%.2f s", seconds);
  else if (seconds >= 0.9995e-3)
    std::snprintf(buf, sizeof buf, "%.3g ms", seconds * 1e3);
  else
    std::snprintf(buf, sizeof buf, "%.3g us", seconds * 1e6);
  return buf;
}

// Runs f in a child limited to `budget` CPU seconds and 4 GiB; nullopt when
// the child was stopped by the limit (or failed). Row is a plain struct
// with a `verdict` text, sent back through a pipe.
template <class Row, class F>
std::optional<Row> in_child(F f, double budget, std::string& why) {
  int fd[2];
  if (pipe(fd) != 0) return std::nullopt;
  std::fflush(stdout);
  const pid_t pid = fork();
  if (pid == 0) {
    close(fd[0]);
    const auto secs = static_cast<rlim_t>(budget + 0.999);
    rlimit cpu{secs, secs + 2}, mem{rlim_t{4} << 30, rlim_t{4} << 30};
    setrlimit(RLIMIT_CPU, &cpu);
    setrlimit(RLIMIT_AS, &mem);
    Row row;
    try {
      row = f();
    } catch (const std::bad_alloc&) {
      _exit(3);
    } catch (const std::exception& e) {
      std::snprintf(row.verdict, sizeof row.verdict, "error %s", e.what());
    }
    const auto written = write(fd[1], &row, sizeof row);
    _exit(written == static_cast<ssize_t>(sizeof row) ? 0 : 4);
  }
  close(fd[1]);
  Row row;
  const auto got = read(fd[0], &row, sizeof row);
  close(fd[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0 && got == static_cast<ssize_t>(sizeof row)) return row;
  why = WIFSIGNALED(status) ? "exceeded " + time_text(budget) + " CPU"
                            : (WIFEXITED(status) && WEXITSTATUS(status) == 3 ? "exceeded 4 GiB" : "failed");
  return std::nullopt;
}

}  // namespace nvis::bench
