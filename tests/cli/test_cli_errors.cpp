// Every error rule of the protocol: the answer is {"error", "rule"} with the
// id and op echoed where known, and the next line is still answered.
#include <catch2/catch.hpp>

#include "process.hpp"
#include "queries.hpp"

using namespace nvis_test;

namespace {

struct BadLine {
  std::string line;
  std::string rule;
  bool echoes_id;  // the line carries "id": 1 and it can be known
};

const std::string side2 = R"("op":"side","id":1)";
const std::string stabs3 = R"("op":"stabs","id":1,"line":[[0,0,-1],[0,0,1]])";

const std::vector<BadLine> bad_lines{
    {"not json", "json.parse", false},
    {"", "json.parse", false},
    {R"({"op":"side","id":1,"line":[[0,0],[1,0]],"flat":[[NaN,0]]})", "json.parse", false},
    {"[1,2]", "query.object", false},
    {R"({"id":1})", "query.op", true},
    {R"({"op":5,"id":1})", "query.op", true},
    {R"({"op":"nope","id":1})", "query.unknown_op", true},
    {"{" + side2 + R"(,"kernel":"mpfr","line":[[0,0],[1,0]],"flat":[[0,1]]})", "query.kernel", true},
    {"{" + side2 + R"(,"line":[[0,0],[1,0]]})", "query.missing_member", true},
    {"{" + side2 + R"(,"flat":[[0,1]]})", "query.missing_member", true},
    {"{" + side2 + R"(,"line":[[0,0],[1,0],[2,0]],"flat":[[0,1]]})", "line.two_points", true},
    {"{" + side2 + R"(,"line":"PQ","flat":[[0,1]]})", "line.two_points", true},
    {"{" + side2 + R"(,"line":[[0,0],[1,0]],"flat":[[0,1],[1,1]]})", "flat.count", true},
    {"{" + side2 + R"(,"line":[[0,0],[1,0]],"flat":{"p":[0,1]}})", "flat.count", true},
    {"{" + side2 + R"(,"line":[[0,0],[0,0]],"flat":[[0,1]]})", "line.distinct_points", true},
    {"{" + side2 + R"(,"line":[5,[1,0]],"flat":[[0,1]]})", "point.array", true},
    {"{" + side2 + R"(,"line":[[0,0],[1,0]],"flat":[7]})", "point.array", true},
    {"{" + side2 + R"(,"line":[[0,"0"],[1,0]],"flat":[[0,1]]})", "point.number", true},
    {"{" + side2 + R"(,"line":[[0,0],[1,0]],"flat":[[0,true]]})", "point.number", true},
    {"{" + side2 + R"(,"line":[[0],[1]],"flat":[]})", "point.dimension", true},
    {"{" + side2 + R"(,"line":[[0,0,0,0,0,0],[1,0,0,0,0,0]],"flat":[]})", "point.dimension", true},
    {"{" + side2 + R"(,"line":[[0,0],[1,0,0]],"flat":[[0,1]]})", "point.mixed_dimensions", true},
    {"{" + side2 + R"(,"line":[[0,0],[1,0]],"flat":[[0,1,2]]})", "point.mixed_dimensions", true},
    {"{" + side2 + R"(,"line":[[0,0],[1,0]],"flat":[[0,1e999]]})", "number.range", true},
    {R"({"op":"side","line":[[0,0],[1,0]],"flat":[[-1e999,1]],"id":1})", "number.range", true},
    {R"({"id":[1e400],"op":"side","line":[[0,0],[1,0]],"flat":[[0,1]]})", "number.range", false},
    {"{" + stabs3 + R"(,"face":"triangle"})", "face.array", true},
    {"{" + stabs3 + R"(})", "query.missing_member", true},
    {"{" + stabs3 + R"(,"face":[[0,0,0],[1,0,0]]})", "face.too_few_points", true},
    {"{" + stabs3 + R"(,"face":[[0,0,0],[1,0,0],[1,0,0],[0,0,0]]})", "face.too_few_points", true},
    {"{" + stabs3 + R"(,"face":[[0,0,0],[1,0,0],[2,0,0]]})", "face.degenerate", true},
    {"{" + stabs3 + R"(,"face":[[0,0,0],[1,0,0],[0,1,0],[1,1,1e-300]]})", "face.not_planar", true},
    {"{" + stabs3 + R"(,"face":[[0,0,0],[1,0,0],[0,1]]})", "point.mixed_dimensions", true},
    {R"({"op":"stabs","id":1,"line":[[1,1,1],[1,1,1]],"face":[[0,0,0],[1,0,0],[0,1,0]]})", "line.distinct_points",
     true},
    {R"({"op":"side","line":[[0,0],[1,0]],"flat":[[0,1]],"id":)" + std::string(1001, '[') + std::string(1001, ']') + "}",
     "query.id", false},
};

}  // namespace

TEST_CASE("each bad line gets an error naming its rule, and processing goes on") {
  std::vector<std::string> lines;
  for (const auto& bad : bad_lines) lines.push_back(bad.line);
  const std::string good = R"({"op":"side","line":[[0,0],[1,0]],"flat":[[0,1]],"id":"last"})";
  lines.push_back(good);
  const auto answers = query_lines(lines);
  REQUIRE(answers.size() == lines.size());
  for (std::size_t i = 0; i < bad_lines.size(); ++i) {
    INFO(bad_lines[i].line.substr(0, 200) << "\n -> " << answers[i].substr(0, 300));
    const json answer = json::parse(answers[i]);
    CHECK(answer.value("rule", "") == bad_lines[i].rule);
    CHECK_FALSE(answer.value("error", "").empty());
    CHECK(answer.contains("id") == bad_lines[i].echoes_id);
    if (bad_lines[i].echoes_id) CHECK(answer["id"] == 1);
    const bool op_known = bad_lines[i].rule != "json.parse" && bad_lines[i].line.find(R"("op":")") != std::string::npos;
    CHECK(answer.contains("op") == op_known);
  }
  CHECK(json::parse(answers.back()) == json{{"id", "last"}, {"sign", 1}});
}

TEST_CASE("the error messages say what is wrong") {
  const auto answers = query_lines({
      R"({"op":"side","line":[[0,0],[1,0]],"flat":[[NaN,0]]})",
      R"({"op":"nope"})",
      R"({"op":"side","line":[[0,0],[1,0,0]],"flat":[[0,1]]})",
      R"({"op":"stabs","line":[[0,0,-1],[0,0,1]],"face":[[0,0,0],[1,0,0],[0,1,0],[1,1,1]]})",
  });
  REQUIRE(answers.size() == 4);
  CHECK(json::parse(answers[0])["error"].get<std::string>().find("NaN") != std::string::npos);
  CHECK(json::parse(answers[1])["error"].get<std::string>().find("side, stabs") != std::string::npos);
  CHECK(json::parse(answers[2])["error"].get<std::string>().find("line point 1 has 3 coordinates") != std::string::npos);
  CHECK(json::parse(answers[3])["error"].get<std::string>().find("point 3") != std::string::npos);
}
