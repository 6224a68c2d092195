// Valid `side` and `stabs` queries in n = 2..5, checked against answers known
// by construction or computed independently (integer determinants).
#include <catch2/catch.hpp>

#include <random>

#include "process.hpp"
#include "queries.hpp"

using namespace nvis_test;

namespace {

json ask(const json& query, const std::vector<std::string>& args = {}) {
  const auto lines = query_lines({query.dump()}, args);
  REQUIRE(lines.size() == 1);
  return json::parse(lines[0]);
}

int sign_of(const json& query) {
  const json answer = ask(query);
  INFO(query.dump() << " -> " << answer.dump());
  REQUIRE(answer.contains("sign"));
  return answer["sign"].get<int>();
}

std::string stab_result(const json& query) {
  const json answer = ask(query);
  INFO(query.dump() << " -> " << answer.dump());
  REQUIRE(answer.contains("result"));
  return answer["result"].get<std::string>();
}

}  // namespace

TEST_CASE("side of the line O e1 against the flat e2..en is (-1)^n") {
  for (std::size_t n = 2; n <= 5; ++n) {
    std::vector<Coords> flat;
    for (std::size_t i = 1; i < n; ++i) flat.push_back(axis_point(n, i));
    const Coords o = axis_point(n, n), e1 = axis_point(n, 0);
    const int expected = n % 2 == 0 ? 1 : -1;
    CHECK(sign_of(side_query(o, e1, flat)) == expected);
    CHECK(sign_of(side_query(e1, o, flat)) == -expected);
    flat[0] = Coords(n, 0.0);  // the flat now meets the line at O
    CHECK(sign_of(side_query(o, e1, flat)) == 0);
  }
}

TEST_CASE("side equals the sign of the exact integer determinant on grid points") {
  std::mt19937_64 random(20261213);
  std::uniform_int_distribution<int> coordinate(-2, 2);  // small: many exact degeneracies
  for (std::size_t n = 2; n <= 5; ++n) {
    std::vector<std::string> lines;
    std::vector<int> expected;
    while (lines.size() < 60) {
      std::vector<Coords> points(n + 1, Coords(n));
      std::vector<std::vector<__int128>> rows(n + 1, std::vector<__int128>(n + 1, 1));
      for (std::size_t r = 0; r <= n; ++r)
        for (std::size_t c = 0; c < n; ++c) rows[r][c] = points[r][c] = coordinate(random);
      if (points[0] == points[1]) continue;
      const std::vector<Coords> flat(points.begin() + 2, points.end());
      for (const char* kernel : {"filtered", "exact"}) {
        lines.push_back(with_kernel(side_query(points[0], points[1], flat), kernel).dump());
        expected.push_back(integer_determinant_sign(rows));
      }
    }
    const auto answers = query_lines(lines);
    REQUIRE(answers.size() == lines.size());
    for (std::size_t i = 0; i < lines.size(); ++i) {
      INFO(lines[i] << " -> " << answers[i]);
      CHECK(json::parse(answers[i]).value("sign", 99) == expected[i]);
    }
  }
}

TEST_CASE("stabs against the simplex O, 2e1, .., 2e(n-1) in the hyperplane x_n = 0") {
  for (std::size_t n = 2; n <= 5; ++n) {
    std::vector<Coords> face{axis_point(n, n)};
    for (std::size_t i = 0; i + 1 < n; ++i) face.push_back(axis_point(n, i, 2));
    face.push_back(axis_point(n, 0, 1));  // on an edge: not extreme, ignored
    auto vertical = [n](double x) {
      Coords p(n, x), q(n, x);
      p[n - 1] = -1;
      q[n - 1] = 1;
      return std::pair{p, q};
    };
    const auto inside = vertical(0.2), corner = vertical(0), outside = vertical(3);
    CHECK(stab_result(stabs_query(inside.first, inside.second, face)) == "interior");
    CHECK(stab_result(stabs_query(corner.first, corner.second, face)) == "boundary");
    CHECK(stab_result(stabs_query(outside.first, outside.second, face)) == "miss");
    Coords slant_p(n, 0.125), slant_q(n, 0.375);
    slant_p[n - 1] = -1;
    slant_q[n - 1] = 1;
    CHECK(stab_result(stabs_query(slant_p, slant_q, face)) == "interior");
    const Coords in_plane_p = axis_point(n, 0, -1), in_plane_q = axis_point(n, 0, 5);
    CHECK(stab_result(stabs_query(in_plane_p, in_plane_q, face)) == "in_plane");
    Coords above_p = in_plane_p, above_q = in_plane_q;
    above_p[n - 1] = above_q[n - 1] = 1;
    CHECK(stab_result(stabs_query(above_p, above_q, face)) == "miss");  // parallel
  }
}

TEST_CASE("numbers are read as the nearest double") {
  const std::string underflow = R"({"op":"side","line":[[0,0],[2,0]],"flat":[[1,1e-400]]})";
  CHECK(json::parse(query_lines({underflow})[0])["sign"] == 0);
  // 2^53 + 1 is not a double; the nearest is 2^53, which lies on the line
  // through (0, 0) and (2^53, 2^53).
  const std::string big = R"({"op":"side","line":[[0,0],[9007199254740992,9007199254740992]],)"
                          R"("flat":[[9007199254740993,9007199254740992]]})";
  CHECK(json::parse(query_lines({big})[0])["sign"] == 0);
  const std::string tenth = R"({"op":"side","line":[[0,0],[1,3]],"flat":[[0.1,0.3]]})";
  CHECK(json::parse(query_lines({tenth})[0])["sign"] != 0);  // 0.3 is not 3 * 0.1 exactly
}

TEST_CASE("id is echoed unchanged, whatever JSON value it is") {
  const json query = side_query({0, 0}, {1, 0}, {{0, 1}});
  for (const json& id : {json(7), json(-0.1), json("a b"), json(nullptr), json::parse(R"({"k":[1,{"x":true}]})"),
                        json::parse("[1,2,3]"), json(18446744073709551615ull)}) {
    json q = query;
    q["id"] = id;
    const json answer = ask(q);
    CHECK(answer["id"] == id);
    CHECK(answer["sign"] == 1);
  }
  CHECK_FALSE(ask(query).contains("id"));
}
