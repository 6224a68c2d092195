#pragma once
// What the visibility scenes of a run ended in, per dimension and scene
// generator: the answer (none, partial, full), visibility.undecided, a
// refusal by its rule (face.*, faces.coplanar), any other error by its
// rule, the checks that failed on them, notes (what the oracle said), and
// the CPU time with the slowest scene. A scene is counted when it starts
// and again by its outcome when it ends, so that a scene that escaped
// without an outcome shows as counts that do not add up.
#include <cstdint>
#include <cstdio>
#include <map>
#include <string>
#include <utility>

namespace nvis::fuzz {

struct OutcomeRow {
  std::uint64_t scenes = 0, failed_scenes = 0;
  std::map<std::string, std::uint64_t> outcomes, failures, notes;
  double cpu_seconds = 0, slowest_seconds = 0;
  std::uint64_t slowest_case = 0;

  std::uint64_t ended() const {
    std::uint64_t sum = 0;
    for (const auto& [name, count] : outcomes) sum += count;
    return sum;
  }
  std::uint64_t outcome(const std::string& name) const {
    const auto it = outcomes.find(name);
    return it == outcomes.end() ? 0 : it->second;
  }
};

// The kinds of outcome, for the table's columns.
inline bool is_answer(const std::string& o) {
  return o == "none" || o == "partial" || o == "full";
}
inline bool is_refusal(const std::string& o) {
  return o.starts_with("face.") || o == "faces.coplanar";
}
inline bool is_undecided(const std::string& o) {
  return o == "visibility.undecided";
}

class OutcomeTable {
 public:
  using Key = std::pair<std::size_t, std::string>;  // n, generator

  void start(std::size_t n, const std::string& gen) { ++rows_[{n, gen}].scenes; }
  void end(std::size_t n, const std::string& gen, const std::string& outcome, double cpu_seconds,
           std::uint64_t case_id) {
    OutcomeRow& r = rows_[{n, gen}];
    ++r.outcomes[outcome];
    r.cpu_seconds += cpu_seconds;
    if (cpu_seconds >= r.slowest_seconds) r.slowest_seconds = cpu_seconds, r.slowest_case = case_id;
  }
  void failed(std::size_t n, const std::string& gen, const std::string& check) {
    ++rows_[{n, gen}].failures[check];
  }
  void failed_scene(std::size_t n, const std::string& gen) { ++rows_[{n, gen}].failed_scenes; }
  void note(std::size_t n, const std::string& gen, const std::string& what) { ++rows_[{n, gen}].notes[what]; }

  const std::map<Key, OutcomeRow>& rows() const { return rows_; }

  // Every scene that started has exactly one outcome.
  bool adds_up() const {
    for (const auto& [key, row] : rows_)
      if (row.ended() != row.scenes) return false;
    return true;
  }

 private:
  std::map<Key, OutcomeRow> rows_;
};

inline void print_counts(const char* title, const std::map<std::string, std::uint64_t>& counts) {
  if (counts.empty()) return;
  std::printf("      %s:", title);
  for (const auto& [name, count] : counts) std::printf(" %s %llu,", name.c_str(), (unsigned long long)count);
  std::printf("\n");
}

// Sums one kind of outcome over a row.
template <class Pred>
std::uint64_t count_if(const OutcomeRow& r, Pred p) {
  std::uint64_t sum = 0;
  for (const auto& [name, count] : r.outcomes)
    if (p(name)) sum += count;
  return sum;
}

// One row: the counts, then the rules behind the refusals and other
// outcomes, the failed checks and the notes. The undecided rate is over
// the scenes that reached a decision (answered or undecided).
inline void print_row(std::size_t n, const std::string& gen, const OutcomeRow& r) {
  const auto answers = count_if(r, is_answer), undecided = r.outcome("visibility.undecided");
  const auto other = r.ended() - answers - undecided - count_if(r, is_refusal);
  const double rate = answers + undecided ? 100.0 * double(undecided) / double(answers + undecided) : 0;
  std::printf("  %-2zu %-10s %7llu %6llu %7llu %6llu %9llu %6.2f%% %7llu %6llu %7llu %9.1f %.2f, %llu\n", n,
              gen.c_str(), (unsigned long long)r.scenes, (unsigned long long)r.outcome("none"),
              (unsigned long long)r.outcome("partial"), (unsigned long long)r.outcome("full"),
              (unsigned long long)undecided, rate, (unsigned long long)count_if(r, is_refusal),
              (unsigned long long)other, (unsigned long long)r.failed_scenes, r.cpu_seconds,
              r.slowest_seconds, (unsigned long long)r.slowest_case);
  std::map<std::string, std::uint64_t> refusals, errors;
  for (const auto& [name, count] : r.outcomes)
    if (is_refusal(name))
      refusals[name] = count;
    else if (!is_answer(name) && !is_undecided(name))
      errors[name] = count;
  print_counts("refusals", refusals);
  print_counts("other outcomes", errors);
  print_counts("failed checks", r.failures);
  print_counts("notes", r.notes);
}

inline void print(const OutcomeTable& t) {
  if (t.rows().empty()) return;
  std::printf("visibility scenes per n and generator:\n");
  std::printf("  %-2s %-10s %7s %6s %7s %6s %9s %7s %7s %6s %7s %9s %s\n", "n", "generator", "scenes", "none",
              "partial", "full", "undecided", "rate", "refused", "other", "failed", "cpu s",
              "slowest (s, case)");
  for (const auto& [key, row] : t.rows()) print_row(key.first, key.second, row);
  std::printf("  outcome counts %s\n", t.adds_up() ? "add up" : "DO NOT ADD UP");
}

}  // namespace nvis::fuzz
