#include "query/command.hpp"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <iostream>
#include <map>
#include <memory>
#include <string>

#include "query/op.hpp"
#include "query/serve.hpp"

namespace nvis::cli {

namespace {

struct QueryOptions {
  std::string kernel = "filtered";
  double limit_seconds = 0;  // 0: none
  std::uint64_t limit_work = 0;
};

// CLI11's PositiveNumber lets "inf" through; a limit must be finite.
const CLI::Validator positive_finite(
    [](const std::string& text) {
      double x = 0;
      if (!CLI::detail::lexical_cast(text, x) || !(x > 0) || !std::isfinite(x))
        return "must be a positive finite number, got " + text;
      return std::string();
    },
    "POSITIVE");

// Digits only, within 64 bits: CLI11 reads "-1" into an unsigned option as
// 2^64 - 1 and lets an overflowing number through.
const CLI::Validator positive_whole(
    [](const std::string& text) {
      std::uint64_t x = 0;
      const char* end = text.data() + text.size();
      const auto [at, error] = std::from_chars(text.data(), end, x);
      if (text.empty() || text[0] == '-' || error != std::errc() || at != end || x == 0)
        return "must be a positive whole number below 2^64, got " + text;
      return std::string();
    },
    "POSITIVE");

query::Defaults defaults_of(const QueryOptions& o) {
  const std::map<std::string, query::Kernel> kernels{{"double", query::Kernel::Double},
                                                     {"filtered", query::Kernel::Filtered},
                                                     {"exact", query::Kernel::Exact}};
  query::Defaults d{kernels.at(o.kernel), {}};
  if (o.limit_seconds > 0) d.limit.seconds = o.limit_seconds;
  if (o.limit_work > 0) d.limit.work = o.limit_work;
  return d;
}

}  // namespace

void add_query_command(CLI::App& app) {
  auto* command = app.add_subcommand("query", "Answer JSON Lines queries (ops: " + query::op_names() +
                                                  ") from standard input on standard output, one line each");
  auto o = std::make_shared<QueryOptions>();
  command->add_option("--kernel", o->kernel, "Kernel for queries without a \"kernel\" member")
      ->check(CLI::IsMember({"double", "filtered", "exact"}))
      ->capture_default_str();
  command
      ->add_option("--limit-seconds", o->limit_seconds,
                   "CPU seconds a query without a \"limit\" member may take before it is answered "
                   "limit.exceeded")
      ->check(positive_finite);
  command
      ->add_option("--limit-work", o->limit_work,
                   "Work units a query without a \"limit\" member may take (deterministic, unlike seconds)")
      ->check(positive_whole);
  command->callback([o] {
    // Answers are flushed one by one, so stdio synchronisation buys nothing.
    std::ios::sync_with_stdio(false);
    std::cin.tie(nullptr);
    if (!query::serve(std::cin, std::cout, defaults_of(*o))) {
      // CLI11 exits quietly on RuntimeError, so the reason is told here.
      std::cerr << "nvis query: reading standard input or writing standard output failed: " << std::strerror(errno)
                << '\n';
      throw CLI::RuntimeError(1);
    }
  });
}

}  // namespace nvis::cli
