#pragma once
// One visibility scene of a generator (scene_generators.hpp) through every
// check (check_visibility.hpp), the oracle when asked (check_oracle.hpp),
// and the rule of what a scene may end in: an answer; visibility.undecided
// (a documented residue at n = 4, 5, docs/visibility.md: counted, a failure
// only with fail_on_undecided); a refusal (face.*, faces.coplanar) only of
// a scene the generator does not promise valid, and with the oracle only
// where it finds the face or the pair invalid; limit.exceeded only under
// the scene's CPU limit. Any other outcome is a failure. The outcome, the
// failed checks and the CPU time go to the report's outcome table.
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <limits>
#include <optional>
#include <random>
#include <string>

#include "nvis/kernels/budget.hpp"
#include "nvis_fuzz/check_oracle.hpp"
#include "nvis_fuzz/check_visibility.hpp"
#include "nvis_fuzz/scene_generators.hpp"

namespace nvis::fuzz {

struct SceneSettings {
  bool oracle = false;
  std::size_t segments = 0;  // the oracle's segments per scene for n >= 3 (0: kOracleSegments)
  bool fail_on_undecided = false;
  double cpu_seconds = 0;     // the scene's CPU limit, all kernels and checks together (0: none)
  std::uint64_t case_id = 0;  // names the slowest scene in the table
};

// Why a scene's outcome is a failure ("" when it is allowed).
inline std::string unexpected_outcome(const std::string& outcome, Generator g, const SceneSettings& s) {
  if (is_answer(outcome)) return "";
  if (is_undecided(outcome))
    return s.fail_on_undecided ? "visibility.undecided (--fail-on-undecided on)" : "";
  if (is_refusal(outcome))
    return promises_valid(g) ? "the refusal " + outcome + " of a scene the generator promises valid" : "";
  if (outcome == "limit.exceeded" && s.cpu_seconds > 0) return "";
  return "the unexpected outcome " + outcome;
}

// The checks under the scene's CPU limit; returns the outcome. A passed
// limit ends the scene wherever it is; any other error that reaches here
// escaped a check that expected none, and fails.
template <std::size_t n>
std::string run_scene_checks(Report& rep, Generator g, const SceneInput<n>& in, BuildOptions o, Source& src,
                             const SceneSettings& s, const std::string& desc) {
  Budget budget;
  std::optional<BudgetScope> scope;
  if (s.cpu_seconds > 0) scope.emplace(budget.limit_cpu_seconds(s.cpu_seconds));
  try {
    const SceneRun<n> run = check_scene<n>(rep, in, o);
    if (!run.lazy.empty() && run.lazy != run.outcome())
      rep.outcomes().note(n, name(g), run.outcome() + ", from scratch " + run.lazy);
    if (s.oracle) {
      std::mt19937_64 rng(src.below(std::numeric_limits<std::uint64_t>::max()));
      check_oracle<n>(rep, in, run, name(g), s.segments ? s.segments : kOracleSegments<n>, rng, desc);
    }
    return run.outcome();
  } catch (const Error& e) {
    if (e.rule() == "limit.exceeded" && s.cpu_seconds > 0) return e.rule();
    rep.fail(named<n>("visibility/escaped"), "the error " + e.rule() + " escaped the checks on " + desc);
    return "escaped " + e.rule();
  } catch (const std::exception& e) {
    rep.fail(named<n>("visibility/escaped"), std::string("the exception ") + e.what() + " on " + desc);
    return "escaped exception";
  }
}

template <std::size_t n>
void visibility_scene(Report& rep, Generator g, const SceneInput<n>& in, BuildOptions o, Source& src,
                      const SceneSettings& s) {
  const std::string gen = name(g), desc = describe_scene<n>(in, o);
  const std::size_t before = rep.failures().size();
  const auto start = ThreadCpuClock::now();
  rep.outcomes().start(n, gen);
  const std::string outcome = run_scene_checks<n>(rep, g, in, o, src, s, desc);
  const std::string bad = unexpected_outcome(outcome, g, s);
  if (!bad.empty()) rep.fail(named<n>("visibility/outcome"), bad + " on " + desc);
  const std::chrono::duration<double> used = ThreadCpuClock::now() - start;
  rep.outcomes().end(n, gen, outcome, used.count(), s.case_id);
  rep.trace_line(gen + " scene: " + outcome + " in " + std::to_string(used.count()) + " s of CPU");
  for (std::size_t i = before; i < rep.failures().size(); ++i)
    rep.outcomes().failed(n, gen, rep.failures()[i].check);
  if (rep.failures().size() > before) rep.outcomes().failed_scene(n, gen);
}

// A scene of the fuzz generator, from the case's pool.
template <std::size_t n>
void check_visibility(Source& src, Report& rep, const Pool<n>& pool, const SceneSettings& s = {}) {
  const SceneInput<n> in = random_scene<n>(src, pool);
  const BuildOptions o = random_options(src);
  visibility_scene<n>(rep, Generator::Fuzz, in, o, src, s);
}

// A scene of one of testing/'s generators.
template <std::size_t n>
void check_testing_scene(Generator g, Source& src, Report& rep, const SceneSettings& s) {
  const SceneInput<n> in = testing_scene<n>(g, src);
  const BuildOptions o = random_options(src);
  visibility_scene<n>(rep, g, in, o, src, s);
}

}  // namespace nvis::fuzz
