// Streaming: each answer arrives before the next line is sent, and the
// program ends with status 0 when its input ends.
#include <catch2/catch.hpp>

#include "process.hpp"
#include "queries.hpp"

using namespace nvis_test;
using namespace std::chrono_literals;

TEST_CASE("nvis query answers each line before the next one is written") {
  Conversation nvis({"query"});
  for (int i = 0; i < 3; ++i) {
    json query = side_query({0, 0}, {1, 0}, {{0.5, i - 1.0}});
    query["id"] = i;
    nvis.send(query.dump());
    const auto answer = nvis.receive(10s);
    REQUIRE(answer);
    const json a = json::parse(*answer);
    CHECK(a["id"] == i);
    CHECK(a["sign"] == i - 1);
  }
  nvis.send("not json");
  const auto error = nvis.receive(10s);
  REQUIRE(error);
  CHECK(json::parse(*error)["rule"] == "json.parse");
  CHECK(nvis.finish() == 0);
}

TEST_CASE("a last line without a newline is answered") {
  const RunResult r = run_nvis({"query"}, side_query({0, 0}, {1, 0}, {{0, 1}}).dump());
  CHECK(r.exit_code == 0);
  CHECK(r.output == "{\"sign\":1}\n");
}

TEST_CASE("nvis query exits non-zero when it cannot write its answers") {
  const RunResult r = run_nvis({"query"}, side_query({0, 0}, {1, 0}, {{0, 1}}).dump() + "\n", "/dev/full");
  CHECK(r.exit_code != 0);
  CHECK_FALSE(r.errors.empty());
}

TEST_CASE("nvis --help and --version") {
  const RunResult help = run_nvis({"--help"}, "");
  CHECK(help.exit_code == 0);
  CHECK(help.output.find("query") != std::string::npos);
  const RunResult version = run_nvis({"--version"}, "");
  CHECK(version.exit_code == 0);
  CHECK(version.output.rfind("nvis ", 0) == 0);
  CHECK(run_nvis({}, "").exit_code != 0);  // a subcommand is required
}
