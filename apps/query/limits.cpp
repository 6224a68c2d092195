#include "query/limits.hpp"

#include <cmath>
#include <string>

#include "nvis/kernels/error.hpp"

namespace nvis::query {

namespace {

using nlohmann::json;

[[noreturn]] void invalid(const std::string& what, const json& got) {
  throw Error("limit.invalid", what + ", got " + got.dump(-1, ' ', false, json::error_handler_t::replace));
}

double read_seconds(const json& value) {
  if (!value.is_number() || !(value.get<double>() > 0))
    invalid("\"limit\": \"seconds\" must be a positive number of CPU seconds", value);
  return value.get<double>();
}

// A positive whole number, written as an integer or not (1e6 is a float in
// JSON's grammar but a whole number).
std::uint64_t read_work(const json& value) {
  if (value.is_number_unsigned() && value.get<std::uint64_t>() > 0) return value.get<std::uint64_t>();
  if (value.is_number_float()) {
    const double w = value.get<double>();
    if (w >= 1 && w < 0x1p64 && std::floor(w) == w) return static_cast<std::uint64_t>(w);
  }
  invalid("\"limit\": \"work\" must be a positive whole number of work units, below 2^64", value);
}

}  // namespace

Limit read_limit(const json& query, const Limit& fallback) {
  const auto it = query.find("limit");
  if (it == query.end()) return fallback;
  if (!it->is_object() || it->empty())
    invalid("\"limit\" must be an object with \"seconds\" and/or \"work\"", *it);
  Limit limit;
  for (const auto& [key, value] : it->items()) {
    if (key == "seconds")
      limit.seconds = read_seconds(value);
    else if (key == "work")
      limit.work = read_work(value);
    else
      invalid("\"limit\" has only \"seconds\" and \"work\", not \"" + key + "\"", *it);
  }
  return limit;
}

}  // namespace nvis::query
