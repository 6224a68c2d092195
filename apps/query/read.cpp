#include "query/read.hpp"

#include <cmath>

#include "query/limits.hpp"

namespace nvis::query {

const nlohmann::json& member(const nlohmann::json& query, const char* key) {
  const auto it = query.find(key);
  if (it == query.end()) throw Error("query.missing_member", std::string("the query has no \"") + key + "\" member");
  return *it;
}

const nlohmann::json& require_array(const nlohmann::json& value, const std::string& what, const std::string& rule,
                                    std::optional<std::size_t> count) {
  if (!value.is_array()) throw Error(rule, what + " must be a JSON array, got " + value.type_name());
  if (count && value.size() != *count)
    throw Error(rule, what + " must have " + std::to_string(*count) + " elements, got " + std::to_string(value.size()));
  return value;
}

double read_number(const nlohmann::json& value, const std::string& what) {
  if (!value.is_number()) throw Error("point.number", what + " is not a number (got " + value.type_name() + ")");
  // Integers convert with round-to-nearest, floats were parsed by strtod to
  // the nearest double: both are the protocol's "nearest double".
  const double x = value.get<double>();
  if (!std::isfinite(x)) throw Error("number.range", what + " is not a finite double");
  return x;
}

std::size_t read_dimension(const nlohmann::json& point, const std::string& what) {
  if (!point.is_array()) throw Error("point.array", what + " is not an array of coordinates");
  const std::size_t n = point.size();
  if (n < 2 || n > 5)
    throw Error("point.dimension", what + " has " + std::to_string(n) + " coordinates; nvis works in dimensions 2 to 5");
  return n;
}

const nlohmann::json& read_line_member(const nlohmann::json& query) {
  return require_array(member(query, "line"), "\"line\"", "line.two_points", 2);
}

const nlohmann::json& read_occluders_member(const nlohmann::json& query) {
  const auto& occ = require_array(member(query, "occluders"), "\"occluders\"", "occluders.array");
  if (occ.size() > max_occluders)
    throw Error("query.too_many_occluders", "a query may have at most " + std::to_string(max_occluders) +
                                                " occluders, got " + std::to_string(occ.size()));
  return occ;
}

}  // namespace nvis::query
