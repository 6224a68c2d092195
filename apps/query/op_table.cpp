#include <string>
#include <utility>

#include "query/op.hpp"

namespace nvis::query {

namespace {

constexpr std::pair<std::string_view, OpFunction> op_table[] = {
    {"side", &answer_side},
    {"stabs", &answer_stabs},
    {"minimal_polytope", &answer_minimal_polytope},
    {"split", &answer_split},
    {"visible", &answer_visible},
    {"visible_from_point", &answer_visible_from_point},
};

}  // namespace

OpFunction find_op(std::string_view name) {
  for (const auto& [op_name, function] : op_table)
    if (op_name == name) return function;
  return nullptr;
}

std::string op_names() {
  std::string names;
  for (const auto& entry : op_table) names += (names.empty() ? "" : ", ") + std::string(entry.first);
  return names;
}

}  // namespace nvis::query
