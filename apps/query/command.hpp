#pragma once
// `nvis query [--kernel double|filtered|exact] [--limit-seconds S]
// [--limit-work W]`: JSON Lines queries on standard input, answers on
// standard output (PROTOCOL.md); the limits are the defaults of queries
// without a "limit" member.
#include <CLI/CLI.hpp>

namespace nvis::cli {

void add_query_command(CLI::App& app);

}  // namespace nvis::cli
