// One query line to one answer line: parse, read op, kernel and limit, hand
// the query to its op under its limit, and turn every failure into the
// protocol's error object.
#include "query/answer.hpp"

#include <algorithm>
#include <exception>
#include <utility>
#include <vector>

#include "nvis/kernels/budget.hpp"
#include "nvis/kernels/error.hpp"
#include "query/op.hpp"
#include "query/parse_line.hpp"

namespace nvis::query {

namespace {

using nlohmann::json;

// An id is echoed by a recursive dump; beyond this nesting the echo could
// exhaust the stack, so deeper ids are refused.
constexpr std::size_t max_id_depth = 1000;

std::size_t nesting_depth(const json& value) {
  std::size_t deepest = 0;
  std::vector<std::pair<const json*, std::size_t>> pending{{&value, 1}};
  while (!pending.empty()) {
    const auto [v, depth] = pending.back();
    pending.pop_back();
    deepest = std::max(deepest, depth);
    if (v->is_structured())
      for (const auto& child : *v) pending.emplace_back(&child, depth + 1);
  }
  return deepest;
}

std::string dump(const json& answer) { return answer.dump(-1, ' ', false, json::error_handler_t::replace); }

// The error answer, with the query's id and op when they can be echoed.
std::string error_line(const Error& e, const json& query) {
  json answer{{"error", e.what()}, {"rule", e.rule()}};
  if (query.is_object()) {
    const auto id = query.find("id");
    if (id != query.end() && nesting_depth(*id) <= max_id_depth && is_as_sent(*id)) answer["id"] = *id;
    const auto op = query.find("op");
    if (op != query.end() && op->is_string() && is_as_sent(*op)) answer["op"] = *op;
  }
  return dump(answer);
}

Kernel read_kernel(const json& query, Kernel default_kernel) {
  const auto it = query.find("kernel");
  if (it == query.end()) return default_kernel;
  if (*it == "double") return Kernel::Double;
  if (*it == "filtered") return Kernel::Filtered;
  if (*it == "exact") return Kernel::Exact;
  throw Error("query.kernel", "\"kernel\" must be \"double\", \"filtered\" or \"exact\", got " + dump(*it));
}

OpFunction read_op(const json& query) {
  const auto it = query.find("op");
  if (it == query.end()) throw Error("query.op", "the query has no \"op\" member; the ops are " + op_names());
  if (!it->is_string()) throw Error("query.op", "\"op\" must be a string naming an op; the ops are " + op_names());
  const OpFunction op = find_op(it->get_ref<const std::string&>());
  if (!op) throw Error("query.unknown_op", "unknown op " + dump(*it) + "; the ops are " + op_names());
  return op;
}

// The op's answer within the query's limit: the budget is this thread's
// while the op runs (budget.hpp), and its limit.exceeded is an error answer
// like any other.
json run_op(OpFunction op, const Query& q, const Limit& limit) {
  if (!limit.any()) return op(q);
  Budget budget;
  if (limit.seconds) budget.limit_cpu_seconds(*limit.seconds);
  if (limit.work) budget.limit_work(*limit.work);
  BudgetScope scope(budget);
  return op(q);
}

json answer_query(const json& query, const Defaults& defaults) {
  if (!query.is_object()) throw Error("query.object", std::string("a query is a JSON object, got ") + query.type_name());
  const auto id = query.find("id");
  if (id != query.end() && nesting_depth(*id) > max_id_depth)
    throw Error("query.id", "the id nests deeper than " + std::to_string(max_id_depth) + " levels");
  const OpFunction op = read_op(query);
  const Kernel kernel = read_kernel(query, defaults.kernel);
  json answer = run_op(op, Query{query, kernel}, read_limit(query, defaults.limit));
  if (id != query.end()) answer["id"] = *id;
  return answer;
}

}  // namespace

std::string answer_line(const std::string& line, const Defaults& defaults) {
  json query;
  try {
    ParsedLine parsed = parse_line(line);
    query = std::move(parsed.value);
    if (parsed.refused) throw Error(parsed.refused->rule, parsed.refused->message);
    return dump(answer_query(query, defaults));
  } catch (const Error& e) {
    return error_line(e, query);
  } catch (const std::exception& e) {
    return error_line(Error("internal", std::string("internal error, please report it: ") + e.what()), query);
  }
}

std::string answer_line(const std::string& line, Kernel default_kernel) {
  return answer_line(line, Defaults{default_kernel, {}});
}

}  // namespace nvis::query
