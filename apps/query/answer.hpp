#pragma once
// The `nvis query` protocol without any I/O: one JSON line in, one JSON line
// out (no newline), never throwing on bad input. The command streams lines
// through it; tests and fuzz targets call it directly.
#include <string>

#include "query/limits.hpp"

namespace nvis::query {

enum class Kernel { Double, Filtered, Exact };

// What a query gets when it does not say: its kernel when it has no
// "kernel" member, its limit when it has no "limit" member.
struct Defaults {
  Kernel kernel = Kernel::Filtered;
  Limit limit;
};

// The answer to one query line.
std::string answer_line(const std::string& line, const Defaults& defaults);

// The same with no default limit.
std::string answer_line(const std::string& line, Kernel default_kernel);

}  // namespace nvis::query
