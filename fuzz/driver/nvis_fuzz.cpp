// nvis-fuzz: the deterministic driver. `nvis-fuzz --seed S --cases N --dim D`
// (D in 2..5 or "all") runs N seeded cases per dimension through every check,
// prints the seed, how often each check ran and Double's disagreements by
// kind, and exits non-zero on any Filtered/Exact disagreement, after printing
// each failing input (hexadecimal floats, replayable).
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "nvis_fuzz/checks.hpp"

namespace {

struct Options {
  unsigned long long seed = 1, cases = 1000;
  std::vector<std::size_t> dims{2, 3, 4, 5};
};

[[noreturn]] void usage() {
  std::fprintf(stderr, "usage: nvis-fuzz [--seed S] [--cases N] [--dim 2|3|4|5|all]\n");
  std::exit(2);
}

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (i + 1 >= argc) usage();
    const std::string v = argv[++i];
    try {
      if (a == "--seed") o.seed = std::stoull(v);
      else if (a == "--cases") o.cases = std::stoull(v);
      else if (a == "--dim" && v == "all") o.dims = {2, 3, 4, 5};
      else if (a == "--dim" && v.size() == 1 && v[0] >= '2' && v[0] <= '5') o.dims = {std::size_t(v[0] - '0')};
      else usage();
    } catch (const std::exception&) {
      usage();
    }
  }
  return o;
}

void print(const char* title, const std::map<std::string, std::uint64_t>& counts) {
  std::printf("%s\n", title);
  for (const auto& [name, count] : counts) std::printf("  %-28s %llu\n", name.c_str(), (unsigned long long)count);
}

}  // namespace

int main(int argc, char** argv) {
  const Options o = parse(argc, argv);
  nvis::fuzz::Report rep;
  for (std::size_t n : o.dims) {
    // One stream per dimension and case, so that a failing case replays alone.
    for (unsigned long long c = 0; c < o.cases; ++c) {
      nvis::fuzz::Source src(o.seed * 0x100000001b3ull + c * 8 + n);
      const std::size_t before = rep.failures().size();
      nvis::fuzz::run_case(n, src, rep, nvis::fuzz::kAll);
      if (rep.failures().size() > before) std::printf("failing case: --seed %llu, n = %zu, case %llu\n", o.seed, n, c);
    }
  }
  std::printf("nvis-fuzz seed %llu, %llu cases per dimension\n", o.seed, o.cases);
  print("checks run:", rep.checks());
  print("Double disagreements with Exact (counted, not failures):", rep.double_disagreements());
  for (const auto& f : rep.failures()) std::printf("FAILURE %s: %s\n", f.check.c_str(), f.detail.c_str());
  std::printf("%zu Filtered/Exact failures\n", rep.failures().size());
  return rep.failures().empty() ? 0 : 1;
}
