// nvis-fuzz: the deterministic driver. `nvis-fuzz --seed S --cases N --dim D`
// (D in 2..5 or "all") [--max-seconds T] runs N seeded cases per dimension
// through every check (stopping early once a dimension has used its share of
// T seconds, so that ctest stays bounded on a loaded machine),
// prints the seed, how often each check ran, Double's disagreements by
// kind and the visibility scenes' outcomes per n and generator
// (scene_outcomes.hpp), and exits non-zero on any failure (a Filtered/Exact
// disagreement, one with the oracle, an outcome a scene may not end in),
// after printing each failing input (hexadecimal floats) and the command
// that replays it. Progress goes to stderr every --progress seconds.
#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "nvis/instances.hpp"
#include "nvis_fuzz/checks.hpp"

namespace {

using nvis::fuzz::Generator;

struct Options {
  unsigned long long seed = 1, cases = 1000;
  double max_seconds = 0;                      // 0: no time limit
  double progress_seconds = 30;                // 0: no progress lines
  long long only_case = -1;                    // --case C: run only case C (to replay a failure)
  bool trace = false;                          // --trace on: name each case on stderr before it runs
  unsigned families = nvis::fuzz::kCertified;  // --double-polytopes on adds Double's polytopes
  std::vector<std::size_t> dims{2, 3, 4, 5};
  std::vector<Generator> generators{Generator::Fuzz};  // of the visibility scenes
  nvis::fuzz::SceneSettings scenes;
};

std::vector<Generator> parse_generators(const std::string& list) {
  if (list == "all") return {std::begin(nvis::fuzz::kGenerators), std::end(nvis::fuzz::kGenerators)};
  std::vector<Generator> out;
  for (std::size_t at = 0; at <= list.size();) {
    const std::size_t end = std::min(list.find(',', at), list.size());
    const auto g = nvis::fuzz::generator_named(list.substr(at, end - at));
    if (!g) throw CLI::ValidationError("--scenes", "unknown generator in " + list);
    out.push_back(*g);
    at = end + 1;
  }
  return out;
}

void add_visibility_options(CLI::App& app, Options& o, std::string& scenes, std::string& oracle) {
  app.add_option("--scenes", scenes,
                 "visibility scene generators: fuzz, slabs, simplices (comma list) or all");
  app.add_option("--oracle", oracle, "on: judge each visibility scene by the independent oracle")
      ->check(CLI::IsMember({"on", "off"}));
  app.add_option("--oracle-segments", o.scenes.segments,
                 "the oracle's segments per scene, n >= 3 (0: default)");
  app.add_flag("--fail-on-undecided", o.scenes.fail_on_undecided, "visibility.undecided is a failure");
  app.add_option("--scene-cpu-seconds", o.scenes.cpu_seconds,
                 "CPU limit of one visibility scene; a scene past it counts as limit.exceeded (0: none)")
      ->check(CLI::NonNegativeNumber);
}

Options parse(int argc, char** argv) {
  Options o;
  CLI::App app{"nvis-fuzz: the seeded fuzz driver (docs/fuzzing.md)"};
  std::string dim = "all", trace = "off", double_polytopes = "off", visibility = "off", scenes = "fuzz",
              oracle = "off";
  app.add_option("--seed", o.seed, "the run's seed");
  app.add_option("--cases", o.cases, "seeded cases per dimension");
  app.add_option("--dim", dim, "2, 3, 4, 5 or all")->check(CLI::IsMember({"2", "3", "4", "5", "all"}));
  app.add_option("--max-seconds", o.max_seconds, "time budget over all dimensions (0: none)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--progress", o.progress_seconds, "seconds between progress lines on stderr (0: none)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--case", o.only_case, "run only this case (to replay a failure)");
  app.add_option("--trace", trace, "on: name each case on stderr before it runs")
      ->check(CLI::IsMember({"on", "off"}));
  app.add_option("--double-polytopes", double_polytopes, "on: Double's polytopes too")
      ->check(CLI::IsMember({"on", "off"}));
  app.add_option("--visibility", visibility, "on: the visibility family too; only: it alone")
      ->check(CLI::IsMember({"on", "off", "only"}));
  add_visibility_options(app, o, scenes, oracle);
  try {
    app.parse(argc, argv);
    o.generators = parse_generators(scenes);
  } catch (const CLI::ParseError& e) {
    std::exit(app.exit(e) == 0 ? 0 : 2);
  }
  if (dim != "all") o.dims = {std::size_t(dim[0] - '0')};
  o.trace = trace == "on";
  o.scenes.oracle = oracle == "on";
  if (double_polytopes == "on") o.families |= nvis::fuzz::kDoublePolytopes;
  if (visibility == "on") o.families |= nvis::fuzz::kVisibility;
  if (visibility == "only") o.families = nvis::fuzz::kVisibility;
  return o;
}

void print(const char* title, const std::map<std::string, std::uint64_t>& counts) {
  std::printf("%s\n", title);
  for (const auto& [name, count] : counts)
    std::printf("  %-28s %llu\n", name.c_str(), (unsigned long long)count);
}

void run_testing_scene(std::size_t n, Generator g, nvis::fuzz::Source& src, nvis::fuzz::Report& rep,
                       const nvis::fuzz::SceneSettings& s) {
  switch (n) {
    case 2:
      return nvis::fuzz::check_testing_scene<2>(g, src, rep, s);
    case 3:
      return nvis::fuzz::check_testing_scene<3>(g, src, rep, s);
    case 4:
      return nvis::fuzz::check_testing_scene<4>(g, src, rep, s);
    default:
      return nvis::fuzz::check_testing_scene<5>(g, src, rep, s);
  }
}

bool has(const Options& o, Generator g) {
  return std::find(o.generators.begin(), o.generators.end(), g) != o.generators.end();
}

// One stream per dimension, case and generator, so that a failing case
// replays alone; the fuzz generator's stream (shared with the other
// families) is the one every seed had before the other generators.
unsigned long long stream(const Options& o, std::size_t n, unsigned long long c, Generator g) {
  return o.seed * 0x100000001b3ull + c * 8 + n + (static_cast<unsigned long long>(g) << 56);
}

// The failures since `before`, at once and flushed: a long run written to a
// file keeps them if it is stopped before its summary.
void print_failing(const Options& o, std::size_t n, unsigned long long c, Generator g,
                   const nvis::fuzz::Report& rep, std::size_t before) {
  std::printf(
      "failing case: --seed %llu, n = %zu, case %llu (replay: nvis-fuzz --seed %llu --dim %zu --case %llu",
      o.seed, n, c, o.seed, n, c);
  if (o.families & nvis::fuzz::kVisibility)
    std::printf(" --visibility %s --scenes %s", o.families == nvis::fuzz::kVisibility ? "only" : "on",
                nvis::fuzz::name(g));
  std::printf(")\n");
  for (std::size_t i = before; i < rep.failures().size(); ++i)
    std::printf("  %s: %s\n", rep.failures()[i].check.c_str(), rep.failures()[i].detail.c_str());
  std::fflush(stdout);
}

// Case c of dimension n: the families on the fuzz generator's stream, then
// one scene of each of testing/'s generators asked for.
void run_one(const Options& o, std::size_t n, unsigned long long c, nvis::fuzz::Report& rep) {
  nvis::fuzz::SceneSettings s = o.scenes;
  s.case_id = c;
  const bool visibility = (o.families & nvis::fuzz::kVisibility) != 0;
  const unsigned families = has(o, Generator::Fuzz) ? o.families : o.families & ~nvis::fuzz::kVisibility;
  std::size_t before = rep.failures().size();
  if (families != 0) {
    nvis::fuzz::Source src(stream(o, n, c, Generator::Fuzz));
    nvis::fuzz::run_case(n, src, rep, families, s);
    if (rep.failures().size() > before) print_failing(o, n, c, Generator::Fuzz, rep, before);
  }
  for (Generator g : o.generators) {
    if (g == Generator::Fuzz || !visibility) continue;
    before = rep.failures().size();
    nvis::fuzz::Source src(stream(o, n, c, g));
    run_testing_scene(n, g, src, rep, s);
    if (rep.failures().size() > before) print_failing(o, n, c, g, rep, before);
  }
}

// One progress line: the cases done in this dimension and the scenes'
// outcomes so far.
void progress(std::size_t n, unsigned long long c, const Options& o, double seconds,
              const nvis::fuzz::Report& rep) {
  std::fprintf(stderr, "nvis-fuzz: n = %zu, %llu of %llu cases, %.0f s, %zu failures;", n, c, o.cases,
               seconds, rep.failures().size());
  for (const auto& [key, row] : rep.outcomes().rows())
    if (key.first == n)
      std::fprintf(stderr, " %s %llu (undecided %llu)", key.second.c_str(), (unsigned long long)row.scenes,
                   (unsigned long long)row.outcome("visibility.undecided"));
  std::fprintf(stderr, "\n");
}

void run_dimension(const Options& o, std::size_t n, nvis::fuzz::Report& rep) {
  const auto start = std::chrono::steady_clock::now();
  const double share = o.max_seconds / static_cast<double>(o.dims.size());
  double last = 0;
  unsigned long long c = 0;
  for (; c < o.cases; ++c) {
    const std::chrono::duration<double> used = std::chrono::steady_clock::now() - start;
    if (share > 0 && used.count() > share) break;
    if (o.progress_seconds > 0 && used.count() - last >= o.progress_seconds)
      progress(n, c, o, last = used.count(), rep);
    if (o.only_case >= 0 && c != static_cast<unsigned long long>(o.only_case)) continue;
    if (o.trace) std::fprintf(stderr, "n = %zu case %llu\n", n, c);
    run_one(o, n, c, rep);
  }
  std::printf("n = %zu: %llu cases\n", n, c);
}

// The table's scenes per n are the visibility checks that ran, counted
// apart by check_scene.
bool scenes_add_up(const nvis::fuzz::Report& rep) {
  if (!rep.outcomes().adds_up()) return false;
  std::map<std::size_t, std::uint64_t> scenes;
  for (const auto& [key, row] : rep.outcomes().rows()) scenes[key.first] += row.scenes;
  for (const auto& [n, count] : scenes) {
    const auto it = rep.checks().find("visibility/n" + std::to_string(n));
    if (it == rep.checks().end() || it->second != count) return false;
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  const Options o = parse(argc, argv);
  nvis::fuzz::Report rep;
  rep.trace(o.trace);
  for (std::size_t n : o.dims) run_dimension(o, n, rep);
  std::printf("nvis-fuzz seed %llu, up to %llu cases per dimension\n", o.seed, o.cases);
  print("checks run:", rep.checks());
  print("Double disagreements with Exact (counted, not failures):", rep.double_disagreements());
  nvis::fuzz::print(rep.outcomes());
  for (const auto& f : rep.failures()) std::printf("FAILURE %s: %s\n", f.check.c_str(), f.detail.c_str());
  std::printf("%zu failures\n", rep.failures().size());
  const bool counted = scenes_add_up(rep);
  if (!counted) std::printf("FAILURE: the scenes' outcome counts do not add up\n");
  return rep.failures().empty() && counted ? 0 : 1;
}
