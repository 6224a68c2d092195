// nvis-fuzz: the deterministic driver. `nvis-fuzz --seed S --cases N --dim D`
// (D in 2..5 or "all") [--max-seconds T] runs N seeded cases per dimension
// through every check (stopping early once a dimension has used its share of
// T seconds, so that ctest stays bounded on a loaded machine),
// prints the seed, how often each check ran and Double's disagreements by
// kind, and exits non-zero on any Filtered/Exact disagreement, after printing
// each failing input (hexadecimal floats, replayable).
#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "nvis/instances.hpp"
#include "nvis_fuzz/checks.hpp"

namespace {

struct Options {
  unsigned long long seed = 1, cases = 1000;
  double max_seconds = 0;                      // 0: no time limit
  long long only_case = -1;                    // --case C: run only case C (to replay a failure)
  bool trace = false;                          // --trace on: name each case on stderr before it runs
  unsigned families = nvis::fuzz::kCertified;  // --double-polytopes on adds Double's polytopes
  std::vector<std::size_t> dims{2, 3, 4, 5};
};

Options parse(int argc, char** argv) {
  Options o;
  CLI::App app{"nvis-fuzz: the seeded fuzz driver (docs/fuzzing.md)"};
  std::string dim = "all", trace = "off", double_polytopes = "off", visibility = "off";
  app.add_option("--seed", o.seed, "the run's seed");
  app.add_option("--cases", o.cases, "seeded cases per dimension");
  app.add_option("--dim", dim, "2, 3, 4, 5 or all")->check(CLI::IsMember({"2", "3", "4", "5", "all"}));
  app.add_option("--max-seconds", o.max_seconds, "time budget over all dimensions (0: none)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--case", o.only_case, "run only this case (to replay a failure)");
  app.add_option("--trace", trace, "on: name each case on stderr before it runs")
      ->check(CLI::IsMember({"on", "off"}));
  app.add_option("--double-polytopes", double_polytopes, "on: Double's polytopes too")
      ->check(CLI::IsMember({"on", "off"}));
  app.add_option("--visibility", visibility, "on: the visibility family too; only: it alone")
      ->check(CLI::IsMember({"on", "off", "only"}));
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    std::exit(app.exit(e) == 0 ? 0 : 2);
  }
  if (dim != "all") o.dims = {std::size_t(dim[0] - '0')};
  o.trace = trace == "on";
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

}  // namespace

int main(int argc, char** argv) {
  const Options o = parse(argc, argv);
  nvis::fuzz::Report rep;
  rep.trace(o.trace);
  for (std::size_t n : o.dims) {
    const auto start = std::chrono::steady_clock::now();
    const double share = o.max_seconds / static_cast<double>(o.dims.size());
    unsigned long long c = 0;
    // One stream per dimension and case, so that a failing case replays alone.
    for (; c < o.cases; ++c) {
      const std::chrono::duration<double> used = std::chrono::steady_clock::now() - start;
      if (share > 0 && used.count() > share) break;
      if (o.only_case >= 0 && c != static_cast<unsigned long long>(o.only_case)) continue;
      if (o.trace) std::fprintf(stderr, "n = %zu case %llu\n", n, c);
      nvis::fuzz::Source src(o.seed * 0x100000001b3ull + c * 8 + n);
      const std::size_t before = rep.failures().size();
      nvis::fuzz::run_case(n, src, rep, o.families);
      if (rep.failures().size() > before)
        std::printf("failing case: --seed %llu, n = %zu, case %llu\n", o.seed, n, c);
    }
    std::printf("n = %zu: %llu cases\n", n, c);
  }
  std::printf("nvis-fuzz seed %llu, up to %llu cases per dimension\n", o.seed, o.cases);
  print("checks run:", rep.checks());
  print("Double disagreements with Exact (counted, not failures):", rep.double_disagreements());
  for (const auto& f : rep.failures()) std::printf("FAILURE %s: %s\n", f.check.c_str(), f.detail.c_str());
  std::printf("%zu Filtered/Exact failures\n", rep.failures().size());
  return rep.failures().empty() ? 0 : 1;
}
