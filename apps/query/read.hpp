#pragma once
// Reading the protocol's values out of a query, validating as it goes: every
// failure throws nvis::Error naming the rule broken (PROTOCOL.md,
// Conventions), with a message that says where in the query it happened.
#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "nvis/geometry/point.hpp"
#include "nvis/kernels/error.hpp"

namespace nvis::query {

// The member `key` of the query object (rule query.missing_member).
const nlohmann::json& member(const nlohmann::json& query, const char* key);

// `value` as a JSON array, of exactly `count` elements when given; `rule`
// is the rule broken otherwise.
const nlohmann::json& require_array(const nlohmann::json& value, const std::string& what, const std::string& rule,
                                    std::optional<std::size_t> count = std::nullopt);

// A JSON number as the double nearest to it, the protocol's exact input.
double read_number(const nlohmann::json& value, const std::string& what);

// The dimension n of a point: its number of coordinates, 2..5.
std::size_t read_dimension(const nlohmann::json& point, const std::string& what);

template <std::size_t n>
Point<n> read_point(const nlohmann::json& value, const std::string& what) {
  if (!value.is_array()) throw Error("point.array", what + " is not an array of coordinates");
  if (value.size() != n)
    throw Error("point.mixed_dimensions", what + " has " + std::to_string(value.size()) +
                                              " coordinates, but the query's first point has " + std::to_string(n));
  Point<n> p;
  for (std::size_t i = 0; i < n; ++i) p[i] = read_number(value[i], "coordinate " + std::to_string(i) + " of " + what);
  return p;
}

template <std::size_t n>
std::vector<Point<n>> read_points(const nlohmann::json& array, const std::string& what) {
  std::vector<Point<n>> points;
  for (std::size_t i = 0; i < array.size(); ++i) points.push_back(read_point<n>(array[i], what + " point " + std::to_string(i)));
  return points;
}

// The two points of a line (already checked to be an array of two), which
// must differ.
template <std::size_t n>
std::array<Point<n>, 2> read_line(const nlohmann::json& line) {
  const std::array<Point<n>, 2> pq{read_point<n>(line[0], "line point 0"), read_point<n>(line[1], "line point 1")};
  if (pq[0] == pq[1]) throw Error("line.distinct_points", "the line's two points coincide; a line needs two distinct points");
  return pq;
}

// The "line" member: an array of two points (rule line.two_points).
const nlohmann::json& read_line_member(const nlohmann::json& query);

// The "occluders" member: an array (rule occluders.array) of at most
// max_occluders elements (query.too_many_occluders).
const nlohmann::json& read_occluders_member(const nlohmann::json& query);

}  // namespace nvis::query
