#pragma once
// A console reporter that ends with one table of CPU times (the median when
// repetitions are on): the shared machine runs several jobs per core, so
// wall time mostly measures the neighbours. Names follow "op/n=3/shape/column";
// each row is a group (everything before the last '/'), with every column's
// time in microseconds, its ratio to `baseline` in brackets, and the factor
// by which `focus` beats each anchor.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <fstream>
#include <map>
#include <string>
#include <vector>

namespace nvis::bench {

class CpuTable : public benchmark::ConsoleReporter {
 public:
  CpuTable(std::vector<std::string> columns, std::string baseline, std::string focus,
           std::vector<std::string> anchors, std::string csv_path)
      : columns_(std::move(columns)),
        baseline_(std::move(baseline)),
        focus_(std::move(focus)),
        anchors_(std::move(anchors)),
        csv_path_(std::move(csv_path)) {}

  void ReportRuns(const std::vector<Run>& runs) override {
    for (const auto& r : runs) {
      if (r.error_occurred) continue;
      const bool median = r.run_type == Run::RT_Aggregate && r.aggregate_name == "median";
      const std::string name = r.run_name.str();
      // Times in the run's unit (microseconds for every polytope benchmark).
      if (median || (r.run_type == Run::RT_Iteration && !us_.count(name))) us_[name] = r.GetAdjustedCPUTime();
    }
    ConsoleReporter::ReportRuns(runs);
  }

  void Finalize() override {
    ConsoleReporter::Finalize();
    print();
  }

 private:
  std::vector<std::string> columns_;
  std::string baseline_, focus_;
  std::vector<std::string> anchors_;
  std::string csv_path_;
  std::map<std::string, double> us_;

  const double* find(const std::string& g, const std::string& c) const {
    const auto it = us_.find(g + "/" + c);
    return it == us_.end() ? nullptr : &it->second;
  }

  void print() const {
    std::map<std::string, bool> groups;
    for (const auto& [name, t] : us_) groups[name.substr(0, name.rfind('/'))] = true;
    std::printf("\nCPU us per call (median), in brackets the ratio to %s in this run\n%-24s",
                baseline_.c_str(), "group");
    for (const auto& c : columns_) std::printf(" %17s", c.c_str());
    for (const auto& a : anchors_) std::printf(" %12s", (a + "/" + focus_).c_str());
    std::printf("\n");
    std::ofstream csv;
    if (!csv_path_.empty()) {
      csv.open(csv_path_);
      csv << "group,column,cpu_us,ratio_to_" << baseline_ << "\n";
    }
    for (const auto& [g, unused] : groups) {
      std::printf("%-24s", g.c_str());
      const double* base = find(g, baseline_);
      for (const auto& c : columns_) {
        const double* t = find(g, c);
        if (t == nullptr) {
          std::printf(" %17s", "-");
          continue;
        }
        const double ratio = base != nullptr ? *t / *base : 0;
        std::printf(" %9.1f (%5.1f)", *t, ratio);
        if (csv.is_open()) csv << g << "," << c << "," << *t << "," << ratio << "\n";
      }
      const double* f = find(g, focus_);
      for (const auto& a : anchors_) {
        const double* t = find(g, a);
        if (f != nullptr && t != nullptr)
          std::printf(" %12.1f", *t / *f);
        else
          std::printf(" %12s", "-");
      }
      std::printf("\n");
    }
  }
};

}  // namespace nvis::bench
