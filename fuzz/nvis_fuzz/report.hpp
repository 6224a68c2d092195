#pragma once
// What a fuzz run saw: how often each check ran, how often Double disagreed
// with Exact (by kind; a statistic, never a failure), the failures, each a
// check name and a description of the input that a person can replay, and
// the outcomes of the visibility scenes (scene_outcomes.hpp).
#include <cstdint>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "nvis_fuzz/scene_outcomes.hpp"

namespace nvis::fuzz {

struct Failure {
  std::string check, detail;
};

class Report {
 public:
  void ran(const std::string& check) { ++checks_[check]; }
  void double_disagrees(const std::string& kind) { ++double_[kind]; }
  void fail(const std::string& check, const std::string& detail) {
    failures_.push_back({check, detail});
    if (abort_on_failure_) {
      std::fprintf(stderr, "nvis-fuzz FAILURE in %s: %s\n", check.c_str(), detail.c_str());
      __builtin_trap();
    }
  }
  // libFuzzer targets stop at the first failure so that the fuzzer keeps the
  // input and can minimize it.
  void abort_on_failure(bool on) { abort_on_failure_ = on; }
  // Expensive checks print their input on stderr before they run, so that
  // an input that hangs can be recovered.
  void trace(bool on) { trace_ = on; }
  void trace_input(const std::string& check, const std::string& input) const {
    if (trace_) std::fprintf(stderr, "  %s on %s\n", check.c_str(), input.c_str());
  }
  void trace_line(const std::string& line) const {
    if (trace_) std::fprintf(stderr, "  %s\n", line.c_str());
  }

  const std::vector<Failure>& failures() const { return failures_; }
  const std::map<std::string, std::uint64_t>& checks() const { return checks_; }
  const std::map<std::string, std::uint64_t>& double_disagreements() const { return double_; }
  OutcomeTable& outcomes() { return outcomes_; }
  const OutcomeTable& outcomes() const { return outcomes_; }

 private:
  std::map<std::string, std::uint64_t> checks_, double_;
  std::vector<Failure> failures_;
  OutcomeTable outcomes_;
  bool abort_on_failure_ = false, trace_ = false;
};

}  // namespace nvis::fuzz
