#pragma once
// The options of a Google Benchmark program that benchmark itself does not
// know, parsed by CLI11: every other argument (benchmark's --benchmark_*
// flags, --help) is left in argv, in order, for benchmark::Initialize.
#include <CLI/CLI.hpp>
#include <cstdlib>
#include <string>
#include <vector>

namespace nvis::bench {

struct ExtraFlags {
  std::string ratio_csv;  // --ratio_csv=PATH: the ratio table as CSV too
};

inline ExtraFlags take_extra_flags(int& argc, char** argv) {
  CLI::App app{"an nvis benchmark"};
  app.allow_extras();
  app.set_help_flag();
  ExtraFlags f;
  app.add_option("--ratio_csv", f.ratio_csv, "also write the ratio table as CSV to this file");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    std::exit(app.exit(e));
  }
  // The remaining arguments are a subsequence of argv, so their strings
  // can be pointed to where they were.
  const std::vector<std::string> rest = app.remaining();
  int out = 1;
  for (int i = 1; i < argc && out - 1 < int(rest.size()); ++i)
    if (rest[std::size_t(out - 1)] == argv[i]) argv[out++] = argv[i];
  argc = out;
  return f;
}

}  // namespace nvis::bench
