#pragma once
// The op registry. An op answers a parsed, well-formed query object (its
// "op" and "kernel" already read) with the members of its answer, and throws
// nvis::Error naming the rule its input broke. To add an op: write
// op_<name>.cpp defining answer_<name>, declare it here, and add it to the
// table in op_table.cpp.
#include <string_view>

#include <nlohmann/json.hpp>

#include "query/answer.hpp"

namespace nvis::query {

struct Query {
  const nlohmann::json& body;
  Kernel kernel;
};

using OpFunction = nlohmann::json (*)(const Query&);

// The op's function, or nullptr for an unknown name.
OpFunction find_op(std::string_view name);

// The known op names, comma separated, for error messages.
std::string op_names();

nlohmann::json answer_side(const Query&);
nlohmann::json answer_stabs(const Query&);
nlohmann::json answer_minimal_polytope(const Query&);
nlohmann::json answer_split(const Query&);
nlohmann::json answer_visible(const Query&);
nlohmann::json answer_visible_from_point(const Query&);

}  // namespace nvis::query
