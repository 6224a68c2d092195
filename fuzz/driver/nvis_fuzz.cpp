// nvis-fuzz: the deterministic driver. `nvis-fuzz --seed S --cases N --dim D`
// (D in 2..5 or "all") [--max-seconds T] runs N seeded cases per dimension
// through every check (stopping early once a dimension has used its share of
// T seconds, so that ctest stays bounded on a loaded machine),
// prints the seed, how often each check ran and Double's disagreements by
// kind, and exits non-zero on any Filtered/Exact disagreement, after printing
// each failing input (hexadecimal floats, replayable).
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

[[noreturn]] void usage() {
  std::fprintf(stderr,
               "usage: nvis-fuzz [--seed S] [--cases N] [--dim 2|3|4|5|all] [--max-seconds T] [--case C] "
               "[--trace on]\n"
               "                 [--double-polytopes on] [--visibility on|only]\n");
  std::exit(2);
}

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (i + 1 >= argc) usage();
    const std::string v = argv[++i];
    try {
      if (a == "--seed")
        o.seed = std::stoull(v);
      else if (a == "--cases")
        o.cases = std::stoull(v);
      else if (a == "--max-seconds")
        o.max_seconds = std::stod(v);
      else if (a == "--case")
        o.only_case = std::stoll(v);
      else if (a == "--trace")
        o.trace = v == "on";
      else if (a == "--double-polytopes" && v == "on")
        o.families |= nvis::fuzz::kDoublePolytopes;
      else if (a == "--visibility" && v == "on")
        o.families |= nvis::fuzz::kVisibility;
      else if (a == "--visibility" && v == "only")
        o.families = nvis::fuzz::kVisibility;
      else if (a == "--dim" && v == "all")
        o.dims = {2, 3, 4, 5};
      else if (a == "--dim" && v.size() == 1 && v[0] >= '2' && v[0] <= '5')
        o.dims = {std::size_t(v[0] - '0')};
      else
        usage();
    } catch (const std::exception&) {
      usage();
    }
  }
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
