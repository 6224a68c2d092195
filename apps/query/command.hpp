#pragma once
// `nvis query [--kernel double|filtered|exact]`: JSON Lines queries on
// standard input, answers on standard output (PROTOCOL.md).
#include <CLI/CLI.hpp>

namespace nvis::cli {

void add_query_command(CLI::App& app);

}  // namespace nvis::cli
