#pragma once
// The limits of `nvis query` (docs/protocol.md, "Limits"): the caps on a
// line's size, checked before any work that grows faster than the line, and
// a query's limit on its own work, run as an nvis::Budget
// (kernels/include/nvis/kernels/budget.hpp) on the thread answering it.
#include <cstddef>
#include <cstdint>
#include <optional>

#include <nlohmann/json.hpp>

namespace nvis::query {

// A longer line is refused unread (rule line.too_long): the parse tree of
// a line costs about ten times its bytes, and the largest queries the
// project has run (640 occluders in the 3-space) are under 200 KB.
inline constexpr std::size_t max_line_bytes = std::size_t{8} << 20;

// A longer number is refused (rule number.too_long): every double has an
// exact decimal form of at most 1,077 characters, and a number's
// conversion grows with its length.
inline constexpr std::size_t max_number_chars = 4096;

// More occluders are refused (rule query.too_many_occluders): the
// visibility tree grows faster than their count.
inline constexpr std::size_t max_occluders = 10000;

// A query's limit: CPU seconds of the thread answering it, work units
// (nvis::Budget), or both; neither is no limit.
struct Limit {
  std::optional<double> seconds;
  std::optional<std::uint64_t> work;
  bool any() const { return seconds || work; }
};

// The query's "limit" member, or `fallback` when it has none. Throws
// nvis::Error (rule limit.invalid) when the member is not an object of a
// positive "seconds" and/or a positive whole "work", and nothing else.
Limit read_limit(const nlohmann::json& query, const Limit& fallback);

}  // namespace nvis::query
