#pragma once
// Parsing one query line. nlohmann refuses a number outside the double range
// (such as 1e999) and stops; the protocol wants that reported as an error
// that still echoes the query's id and op. So do numbers too long to convert
// cheaply (limits.hpp). Such a line is parsed again, once, with each refused
// number replaced by a marker string, and the first one is reported. An id
// holding a marker is not the id sent, so it is not echoed.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "query/limits.hpp"

namespace nvis::query {

// The first refused number of a line: the rule it broke (number.range or
// number.too_long) and the message that says so.
struct RefusedNumber {
  std::string rule, message;
};

struct ParsedLine {
  nlohmann::json value;
  std::optional<RefusedNumber> refused;
};

// Throws nvis::Error when the line is not JSON (rule json.parse) or longer
// than max_line_bytes (line.too_long).
ParsedLine parse_line(const std::string& line);

// False when `value` holds a marker of a refused number.
bool is_as_sent(const nlohmann::json& value);

}  // namespace nvis::query
