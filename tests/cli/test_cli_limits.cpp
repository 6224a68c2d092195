// Limits of `nvis query` (docs/protocol.md, "Limits"): a query's "limit" and
// --limit-seconds / --limit-work stop a slow query with limit.exceeded,
// promptly, and the next line is answered; bad limits are refused with
// limit.invalid; size caps (line length, digits per number, points per face,
// occluders per query) refuse oversized input before any super-linear work.
// Times are the program's CPU time (wait4), which a loaded machine does not
// inflate; the bounds are generous (10x the limit), since a limit that is
// noticed late is a wrong limit, but speed is not what is tested.
#include <catch2/catch.hpp>
#include <cstdint>
#include <string>
#include <vector>

#include "process.hpp"
#include "queries.hpp"

using namespace nvis_test;

namespace {

// A double in [0, 1) from the generator's top 53 bits: the same on every
// platform, unlike std::uniform_real_distribution.
double unit(std::uint64_t& state) {
  state = state * 6364136223846793005ULL + 1442695040888963407ULL;
  return static_cast<double>(state >> 11) * 0x1p-53;
}

// k random points of the hyperplane x_5 = h of the 5-space: a 4-polytope.
json face5(std::uint64_t& state, int k, double h) {
  json face = json::array();
  for (int i = 0; i < k; ++i) face.push_back({unit(state), unit(state), unit(state), unit(state), h});
  return face;
}

// The minimal polytope of two random 4-polytopes of 7 vertices in the
// 5-space: its hull alone (49 generators in 15 dimensions) runs for minutes,
// far beyond the limits below, whatever its face lattice costs.
json slow_query(std::uint64_t seed) {
  std::uint64_t state = seed;
  const json a = face5(state, 7, 0);
  return {{"op", "minimal_polytope"}, {"a", a}, {"b", face5(state, 7, 1)}};
}

const json fast_query = side_query({0, 0}, {1, 0}, {{0, 1}});

// The sanitizer tree's program (-O0, ASan) parses and sorts some 20 times
// slower; the bounds on refusals below only need to tell linear from
// quadratic work, which they still do.
#if defined(__SANITIZE_ADDRESS__)
constexpr double slowdown = 20;
#else
constexpr double slowdown = 1;
#endif

struct Answers {
  std::vector<json> lines;
  double cpu_seconds;
};

Answers ask(const std::vector<std::string>& lines, const std::vector<std::string>& args = {}) {
  std::string input;
  for (const auto& l : lines) input += l + '\n';
  std::vector<std::string> full{"query"};
  full.insert(full.end(), args.begin(), args.end());
  const RunResult r = run_nvis(full, input);
  REQUIRE(r.exit_code == 0);
  Answers out{{}, r.cpu_seconds};
  std::size_t start = 0;
  for (std::size_t end; (end = r.output.find('\n', start)) != std::string::npos; start = end + 1)
    out.lines.push_back(json::parse(r.output.substr(start, end - start)));
  REQUIRE(out.lines.size() == lines.size());
  return out;
}

json with_limit(json query, const json& limit) {
  query["limit"] = limit;
  return query;
}

void check_exceeded(const json& answer, const json& id) {
  INFO(answer.dump());
  CHECK(answer.value("rule", "") == "limit.exceeded");
  CHECK(answer["id"] == id);
  CHECK(answer["op"] == "minimal_polytope");
}

}  // namespace

TEST_CASE("a seconds limit stops a slow query promptly, and the next line is answered") {
  const double seconds = 0.25;
  json slow = with_limit(slow_query(1), {{"seconds", seconds}});
  slow["id"] = "slow";
  const Answers r = ask({slow.dump(), fast_query.dump()});
  check_exceeded(r.lines[0], "slow");
  CHECK(r.lines[0]["error"].get<std::string>().find("0.25 s of CPU time") != std::string::npos);
  CHECK(r.lines[1] == json{{"sign", 1}});
  INFO("CPU time of the whole run: " << r.cpu_seconds << " s");
  CHECK(r.cpu_seconds < 10 * seconds);
}

TEST_CASE("the option --limit-seconds is the default for lines without a limit; a line's limit replaces it") {
  json slow = slow_query(2);
  slow["id"] = 1;
  json own = with_limit(slow_query(3), {{"seconds", 0.2}});
  own["id"] = 2;
  const Answers r = ask({slow.dump(), fast_query.dump(), own.dump()}, {"--limit-seconds", "0.2"});
  check_exceeded(r.lines[0], 1);
  CHECK(r.lines[1] == json{{"sign", 1}});
  check_exceeded(r.lines[2], 2);
  CHECK(r.cpu_seconds < 10 * 0.4);
  // A line's own limit replaces the default: a generous one lets a small
  // query finish under a default that would have stopped it.
  const json small = {{"op", "minimal_polytope"},
                      {"a", {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}},
                      {"b", {{0, 0, 1}, {1, 0, 1}, {0, 1, 1}}},
                      {"limit", {{"work", 1000000000}}}};
  const Answers w = ask({small.dump(), with_limit(small, {{"work", 1}}).dump()}, {"--limit-work", "1"});
  CHECK(w.lines[0].contains("polytopes"));
  CHECK(w.lines[1].value("rule", "") == "limit.exceeded");
}

TEST_CASE("a work limit is deterministic and leaves answers within it unchanged") {
  json slow = with_limit(slow_query(4), {{"work", 20000}});
  slow["id"] = 7;
  const json small = {{"op", "minimal_polytope"},
                      {"a", {{0, 0, 0, 0}, {2, 0, 0, 0}, {0, 2, 0, 0}, {0, 0, 2, 0}}},
                      {"b", {{1, 0, 0, 1}, {0, 1, 0, 1}, {0, 0, 1, 1}, {1, 1, 1, 1}}}};
  const std::vector<std::string> lines{slow.dump(), slow.dump(), small.dump(),
                                       with_limit(small, {{"work", 1e12}, {"seconds", 1000}}).dump()};
  const Answers r = ask(lines);
  check_exceeded(r.lines[0], 7);
  CHECK(r.lines[0] == r.lines[1]);
  CHECK(r.lines[0]["error"].get<std::string>().find("20000 work units") != std::string::npos);
  CHECK(r.lines[2].contains("polytopes"));
  CHECK(r.lines[2] == r.lines[3]);
}

TEST_CASE("a bad limit is refused with limit.invalid, and the next line is answered") {
  const std::vector<json> bad{5,
                              "1s",
                              json::object(),
                              {{"seconds", 0}},
                              {{"seconds", -1}},
                              {{"seconds", "1"}},
                              {{"seconds", nullptr}},
                              {{"work", 0}},
                              {{"work", -3}},
                              {{"work", 1.5}},
                              {{"work", 1e30}},
                              {{"seconds", 1}, {"cpu", 2}}};
  std::vector<std::string> lines;
  for (const auto& limit : bad) {
    json q = with_limit(fast_query, limit);
    q["id"] = 1;
    lines.push_back(q.dump());
  }
  lines.push_back(fast_query.dump());
  const Answers r = ask(lines);
  for (std::size_t i = 0; i < bad.size(); ++i) {
    INFO(lines[i] << "\n -> " << r.lines[i].dump());
    CHECK(r.lines[i].value("rule", "") == "limit.invalid");
    CHECK(r.lines[i]["id"] == 1);
    CHECK(r.lines[i]["op"] == "side");
  }
  CHECK(r.lines.back() == json{{"sign", 1}});
  // An out-of-range number is reported as such, wherever it is.
  const std::string range = R"({"op":"side","line":[[0,0],[1,0]],"flat":[[0,1]],"limit":{"seconds":1e999}})";
  CHECK(ask({range}).lines[0].value("rule", "") == "number.range");
}

TEST_CASE("bad --limit-seconds and --limit-work values are refused") {
  for (const char* v : {"0", "-1", "nan", "inf", "abc"}) {
    INFO(v);
    CHECK(run_nvis({"query", "--limit-seconds", v}, "").exit_code != 0);
  }
  for (const char* v : {"0", "-1", "1.5", "abc", "99999999999999999999"}) {
    INFO(v);
    CHECK(run_nvis({"query", "--limit-work", v}, "").exit_code != 0);
  }
}

namespace {

// A face of k distinct points in the plane x_3 = 0 of the 3-space (or the
// hyperplane x_n = 0), written compactly.
std::string face_line(std::size_t k, std::size_t n) {
  std::string points;
  for (std::size_t i = 0; i < k; ++i) {
    points += (i ? ",[" : "[") + std::to_string(i) + "," + std::to_string(i * i % 7919);
    for (std::size_t j = 2; j < n; ++j) points += ",0";
    points += "]";
  }
  std::string probe;
  for (std::size_t j = 0; j + 1 < n; ++j) probe += "0.5,";
  return R"({"op":"stabs","id":1,"line":[[)" + probe + "-1],[" + probe + R"(1]],"face":[)" + points + "]}";
}

}  // namespace

TEST_CASE("a face of 100,000 points is refused quickly") {
  // Duplicate removal was quadratic before the size cap: 4.3 s for these.
  const Answers r = ask({face_line(100000, 3), fast_query.dump()});
  CHECK(r.lines[0].value("rule", "") == "face.too_many_points");
  CHECK(r.lines[0]["id"] == 1);
  CHECK(r.lines[1] == json{{"sign", 1}});
  INFO("CPU time: " << r.cpu_seconds << " s");
  CHECK(r.cpu_seconds < 2 * slowdown);
}

TEST_CASE("a face of 200,000 points of the 5-space is refused, not searched") {
  // Regression: the cost estimate binomial(k, 4) k overflowed 64 bits from
  // about 100,000 points on, so the cap let the face through to a facet
  // search of 10^25 steps.
  const Answers r = ask({face_line(200000, 5)});
  CHECK(r.lines[0].value("rule", "") == "face.too_many_points");
  CHECK(r.cpu_seconds < 4 * slowdown);
}

TEST_CASE("a query with too many occluders is refused before any work") {
  const std::string segment = "[[0.5,0.4],[0.6,0.6]]";
  std::string occluders;
  const auto line = [&](std::size_t count, const std::string& limit) {
    occluders.clear();
    for (std::size_t i = 0; i < count; ++i) occluders += (i ? "," : "") + segment;
    return R"({"op":"visible","id":3,"a":[[0,0],[1,0]],"b":[[0,1],[1,1]],"occluders":[)" + occluders + "]" +
           limit + "}";
  };
  const Answers r = ask({line(10001, ""), line(10000, R"(,"limit":{"work":100})")});
  CHECK(r.lines[0].value("rule", "") == "query.too_many_occluders");
  CHECK(r.lines[0]["id"] == 3);
  CHECK(r.lines[0]["error"].get<std::string>().find("10000") != std::string::npos);
  // At the cap the query runs, here into its work limit, which is reported
  // as the query's, not as a fault of the occluder being built.
  CHECK(r.lines[1].value("rule", "") == "limit.exceeded");
  CHECK(r.lines[1]["error"].get<std::string>().rfind("the computation passed", 0) == 0);
}

TEST_CASE("a line of 100,000 out-of-range numbers is refused quickly") {
  // Regression: the line was parsed again once per such number.
  std::string face;
  for (int i = 0; i < 100000; ++i) face += i ? ",[1e999,0,0]" : "[1e999,0,0]";
  const Answers r =
      ask({R"({"op":"stabs","id":1,"line":[[0,0,-1],[0,0,1]],"face":[)" + face + "]}", fast_query.dump()});
  CHECK(r.lines[0].value("rule", "") == "number.range");
  CHECK(r.lines[0]["id"] == 1);
  CHECK(r.lines[0]["error"].get<std::string>().find("1e999") != std::string::npos);
  CHECK(r.lines[1] == json{{"sign", 1}});
  CHECK(r.cpu_seconds < 2 * slowdown);
}

TEST_CASE("refused numbers are found in one pass that skips strings") {
  const std::string digits(5000, '1');
  const Answers r = ask({
      R"({"op":"side","id":"1e999","line":[[0,0],[1,0]],"flat":[[0,-2e999]]})",
      R"({"op":"side","id":"a\"1e999","line":[[0,0],[1,0]],"flat":[[0,1]]})",
      R"({"op":"side","id":")" + digits + R"(","line":[[0,0],[1,0]],"flat":[[3e400,-1e999]]})",
  });
  CHECK(r.lines[0] == json{{"error", "the number -2e999 is outside the double range"},
                           {"id", "1e999"},
                           {"op", "side"},
                           {"rule", "number.range"}});
  CHECK(r.lines[1] == json{{"id", "a\"1e999"}, {"sign", 1}});
  CHECK(r.lines[2]["id"] == digits);  // a long string is not a long number
  CHECK(r.lines[2]["error"].get<std::string>().find("3e400") != std::string::npos);
}

TEST_CASE("a number of too many characters is refused, with the id echoed") {
  const std::string digits(5000, '7');
  const Answers r =
      ask({R"({"op":"side","id":1,"line":[[0,0],[1,0]],"flat":[[0,0.)" + digits + "]]}",
           R"({"op":"side","id":2,"line":[[0,0],[1,0]],"flat":[[1e999,0.)" + digits + "]]}",
           R"({"op":"side","id":3,"line":[[0,0],[1,0]],"flat":[[0,0.)" + digits.substr(0, 1000) + "]]}"});
  CHECK(r.lines[0].value("rule", "") == "number.too_long");
  CHECK(r.lines[0]["id"] == 1);
  CHECK(r.lines[1].value("rule", "") == "number.range");  // the first refused number is reported
  CHECK(r.lines[2] == json{{"id", 3}, {"sign", 1}});      // 1,002 characters are fine
}

TEST_CASE("a line over the length cap is refused without being parsed, and the next line is answered") {
  std::string huge = R"({"op":"stabs","id":1,"line":[[0,0,-1],[0,0,1]],"face":[)";
  while (huge.size() <= (std::size_t{8} << 20)) huge += "[0,0,0],";
  huge += "[0,0,0]]}";
  const Answers r = ask({huge, fast_query.dump()});
  CHECK(r.lines[0].value("rule", "") == "line.too_long");
  CHECK_FALSE(r.lines[0].contains("id"));
  CHECK(r.lines[1] == json{{"sign", 1}});
  CHECK(r.cpu_seconds < 2 * slowdown);
}
