#pragma once
// Parsing one query line. nlohmann refuses a number outside the double range
// (such as 1e999) and stops; the protocol wants that reported as an error
// that still echoes the query's id and op, so the line is parsed again with
// each such number replaced by a marker string, and the first one is
// reported. An id holding a marker is not the id sent, so it is not echoed.
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

namespace nvis::query {

struct ParsedLine {
  nlohmann::json value;
  std::optional<std::string> out_of_range_number;  // as written in the line
};

// Throws nvis::Error (rule json.parse) when the line is not JSON.
ParsedLine parse_line(const std::string& line);

// False when `value` holds a marker of an out-of-range number.
bool is_as_sent(const nlohmann::json& value);

}  // namespace nvis::query
