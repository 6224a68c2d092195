#pragma once
// A console reporter that also keeps each benchmark's time (the median when
// repetitions are on) and, at the end, prints every benchmark of a group as
// a ratio to the group's baseline measured in the same run. Names follow
// "op/n=3/class/kernel"; the group is everything before the last '/'. One
// more column compares a focus kernel with an anchor (Filtered against
// CGAL's Epick_d) where the group has both.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <fstream>
#include <map>
#include <string>
#include <vector>

namespace nvis::bench {

class RatioReporter : public benchmark::ConsoleReporter {
 public:
  RatioReporter(OutputOptions options, std::vector<std::string> columns, std::string baseline, std::string focus, std::string anchor,
                std::string csv_path)
      : ConsoleReporter(options),
        columns_(std::move(columns)),
        baseline_(std::move(baseline)),
        focus_(std::move(focus)),
        anchor_(std::move(anchor)),
        csv_path_(std::move(csv_path)) {}

  void ReportRuns(const std::vector<Run>& runs) override {
    for (const auto& r : runs) {
      if (r.error_occurred) continue;
      const bool median = r.run_type == Run::RT_Aggregate && r.aggregate_name == "median";
      const bool single = r.run_type == Run::RT_Iteration;
      const std::string name = r.run_name.str();
      if (median || (single && !times_.count(name))) times_[name] = r.GetAdjustedCPUTime();
    }
    ConsoleReporter::ReportRuns(runs);
  }

  void Finalize() override {
    ConsoleReporter::Finalize();
    print_table();
  }

 private:
  std::vector<std::string> columns_;
  std::string baseline_, focus_, anchor_, csv_path_;
  std::map<std::string, double> times_;  // CPU ns per call: the machine is shared, and wall time counts the others

  std::vector<std::string> groups() const {
    std::vector<std::string> out;
    for (const auto& [name, t] : times_) {
      const std::string g = name.substr(0, name.rfind('/'));
      if (out.empty() || out.back() != g) out.push_back(g);
    }
    return out;
  }

  const double* find(const std::string& name) const {
    const auto it = times_.find(name);
    return it == times_.end() ? nullptr : &it->second;
  }

  // One line per group: each present column's time and its ratio to the
  // baseline, then the focus/anchor ratio when both are there.
  void print_table() const {
    std::FILE* out = stdout;
    std::fprintf(out, "\nCPU ns per call (median), and in brackets the ratio to %s in this run\n", baseline_.c_str());
    std::ofstream csv;
    if (!csv_path_.empty()) {
      csv.open(csv_path_);
      csv << "group,kernel,ns,ratio_to_" << baseline_ << "\n";
    }
    for (const auto& g : groups()) {
      std::fprintf(out, "%-26s", g.c_str());
      const double* base = find(g + "/" + baseline_);
      for (const auto& c : columns_) {
        const double* t = find(g + "/" + c);
        if (t == nullptr) continue;
        const double ratio = base != nullptr ? *t / *base : 0;
        std::fprintf(out, " %s %.1f (%.1f)", c.c_str(), *t, ratio);
        if (csv.is_open()) csv << g << "," << c << "," << *t << "," << ratio << "\n";
      }
      const double* f = find(g + "/" + focus_);
      const double* a = find(g + "/" + anchor_);
      if (f != nullptr && a != nullptr) std::fprintf(out, "  %s/%s %.2f", focus_.c_str(), anchor_.c_str(), *f / *a);
      std::fprintf(out, "\n");
    }
  }
};

}  // namespace nvis::bench
