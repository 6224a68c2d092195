#pragma once
// The `nvis query` protocol without any I/O: one JSON line in, one JSON line
// out (no newline), never throwing on bad input. The command streams lines
// through it; tests and fuzz targets call it directly.
#include <string>

namespace nvis::query {

enum class Kernel { Double, Filtered, Exact };

// The answer to one query line; `default_kernel` is used when the query has
// no "kernel" member.
std::string answer_line(const std::string& line, Kernel default_kernel);

}  // namespace nvis::query
