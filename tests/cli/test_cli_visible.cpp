// The visibility ops through the real `nvis query` program (PROTOCOL.md,
// docs/visibility.md): `visible` with its witnesses and `visible_from_point`
// give answers known by construction in n = 2..5; `filtered` and `exact`
// print identical answers (witnesses and region vertices included) on random
// and degenerate queries; bad input gets an error naming its rule.
#include <catch2/catch.hpp>
#include <iostream>
#include <random>

#include "process.hpp"
#include "queries.hpp"

using namespace nvis_test;

namespace {

using Face = std::vector<Coords>;

json visible_query(const Face& a, const Face& b, const std::vector<Face>& occ) {
  return {{"op", "visible"}, {"a", a}, {"b", b}, {"occluders", occ}};
}

json from_point_query(const Coords& p, const Face& a, const std::vector<Face>& occ) {
  return {{"op", "visible_from_point"}, {"point", p}, {"face", a}, {"occluders", occ}};
}

// The simplex O, s e_1, .., s e_(n-1), lifted to x_n = h (then shifted by d
// along the other axes).
Face simplex(std::size_t n, double s, double h, double d = 0) {
  Face f{Coords(n, d)};
  for (std::size_t i = 0; i + 1 < n; ++i) {
    Coords p(n, d);
    p[i] += s;
    f.push_back(p);
  }
  for (auto& p : f) p[n - 1] = h;
  return f;
}

std::vector<json> ask_all(const std::vector<json>& queries) {
  std::vector<std::string> lines;
  for (const auto& q : queries) lines.push_back(q.dump());
  const auto answers = query_lines(lines);
  REQUIRE(answers.size() == lines.size());
  std::vector<json> out;
  for (const auto& a : answers) out.push_back(json::parse(a));
  return out;
}

// The witness segment [a, b] of an answer.
void check_segment_shape(const json& w, std::size_t n) {
  REQUIRE(w.is_array());
  REQUIRE(w.size() == 2);
  for (const auto& p : w) CHECK(p.size() == n);
}

Coords random_point(std::mt19937_64& rng, std::size_t n, bool grid, double lo, double hi) {
  std::uniform_real_distribution<double> real(lo, hi);
  std::uniform_int_distribution<int> integer(static_cast<int>(lo * 2), static_cast<int>(hi * 2));
  Coords p(n);
  for (auto& x : p) x = grid ? 0.5 * integer(rng) : real(rng);
  return p;
}

// A face of n points at height h (x_n = h), or, for an occluder (h < 0),
// n points anywhere between heights 0 and 1 (on the grid these are often
// degenerate: touching A or B, sharing edges, or in a face's hyperplane).
Face random_face(std::mt19937_64& rng, std::size_t n, bool grid, double h) {
  Face f(n);
  for (auto& p : f) {
    p = random_point(rng, n, grid, -0.5, 1.5);
    if (h >= 0) p[n - 1] = h;
    if (h < 0)
      p[n - 1] = grid ? 0.5 * std::uniform_int_distribution<int>(0, 2)(rng)
                      : std::uniform_real_distribution<double>(0.1, 0.9)(rng);
  }
  return f;
}

std::vector<json> random_queries(std::size_t n, std::size_t count) {
  std::mt19937_64 rng(500 + n);
  std::vector<json> out;
  for (std::size_t i = 0; i < count; ++i) {
    const bool grid = i % 2 == 1;
    const Face a = random_face(rng, n, grid, 0), b = random_face(rng, n, grid, 1);
    std::vector<Face> occ;
    const std::size_t m = n <= 3 ? i % 4 : i % 2 + 1;
    for (std::size_t k = 0; k < m; ++k) occ.push_back(random_face(rng, n, grid, -1));
    out.push_back(visible_query(a, b, occ));
    // A point of B, or (grid) a vertex of B or a point above a vertex of A.
    Coords p = grid ? (i % 4 == 1 ? b[0] : a[1]) : random_point(rng, n, false, 0, 1);
    p[n - 1] = 1;
    out.push_back(from_point_query(p, a, occ));
  }
  return out;
}

// Queries with known answers in dimension n: A and B the simplex with legs
// L = n - 1 at heights 0 and 1, no occluder, one covering the shaft, a small
// one in the middle, and from p = (0.1, .., 0.1, 1) the same with the
// half-space x_0 >= 0.5 at height 0.5 (cut to a big simplex). Small
// occluders elsewhere in the n = 5 shaft can take minutes to build (a
// performance cliff of the split in D = 15), so the scenes are kept to ones
// that build in milliseconds.
std::vector<json> known_queries(std::size_t n) {
  const double L = static_cast<double>(n - 1);
  const Face a = simplex(n, L, 0), b = simplex(n, L, 1);
  const Face cover = simplex(n, 20, 0.5, -2), small = simplex(n, 0.1 * L, 0.5, 0.4);
  Face half = simplex(n, 20, 0.5, -2);
  for (auto& p : half) p[0] = p[0] < 0 ? 0.5 : p[0];
  Coords p(n, 0.1);
  p[n - 1] = 1;
  return {visible_query(a, b, {}),    visible_query(a, b, {cover}),    visible_query(a, b, {small}),
          from_point_query(p, a, {}), from_point_query(p, a, {cover}), from_point_query(p, a, {half})};
}

}  // namespace

TEST_CASE("visible and visible_from_point: known answers in n = 2..5") {
  for (std::size_t n = 2; n <= 5; ++n) {
    INFO("n = " << n);
    const auto r = ask_all(known_queries(n));
    INFO(r[0].dump() << "\n" << r[1].dump() << "\n" << r[2].dump() << "\n" << r[5].dump().substr(0, 200));
    CHECK(r[0]["visibility"] == "full");
    CHECK(r[1]["visibility"] == "none");
    CHECK(r[2]["visibility"] == "partial");
    CHECK(r[0].contains("witness_visible"));
    CHECK_FALSE(r[0].contains("witness_occluded"));
    CHECK_FALSE(r[1].contains("witness_visible"));
    CHECK(r[1].contains("witness_occluded"));
    for (const char* w : {"witness_visible", "witness_occluded"}) {
      CHECK(r[2].contains(w));
      if (r[2].contains(w)) check_segment_shape(r[2][w], n);
    }
    CHECK(r[3]["fraction"].get<double>() == Approx(1).epsilon(1e-12));
    CHECK(r[3]["regions"].size() == 1);
    CHECK(r[4]["fraction"] == 0);
    CHECK(r[4]["regions"].empty());
    // The segment from p to x of A crosses height 0.5 at (x + p)/2: hidden
    // iff x_0 >= 0.9, so the part {x_0 < 0.9} of A is seen.
    const double L = static_cast<double>(n - 1);
    CHECK(r[5]["fraction"].get<double>() == Approx(1 - std::pow((L - 0.9) / L, L)).epsilon(1e-9));
  }
}

TEST_CASE("visible and visible_from_point: filtered and exact answer identically, n = 2..5", "[slow]") {
  for (std::size_t n = 2; n <= 5; ++n) {
    // n = 5: the known scenes (random ones can hit the split's cliff).
    const auto queries = n == 5 ? known_queries(5) : random_queries(n, n <= 3 ? 16 : 4);
    std::vector<json> lines;
    for (const auto& q : queries)
      for (const char* kernel : {"filtered", "exact"}) lines.push_back(with_kernel(q, kernel));
    std::vector<std::string> text;
    for (const auto& l : lines) text.push_back(l.dump());
    const auto answers = query_lines(text);
    REQUIRE(answers.size() == text.size());
    std::size_t errors = 0, verdicts[3] = {0, 0, 0};
    for (std::size_t i = 0; i < answers.size(); i += 2) {
      INFO(text[i] << "\n -> " << answers[i] << "\n vs " << answers[i + 1]);
      CHECK(answers[i] == answers[i + 1]);
      const json a = json::parse(answers[i]);
      if (a.contains("error")) {
        ++errors;
        CHECK_FALSE(a.value("rule", "").empty());
        continue;
      }
      if (a.contains("visibility")) {
        const std::string v = a["visibility"];
        verdicts[v == "none" ? 0 : v == "partial" ? 1 : 2]++;
        CHECK(a.contains("witness_visible") == (v != "none"));
        CHECK(a.contains("witness_occluded") == (v != "full"));
      } else {
        const double f = a.at("fraction").get<double>();
        CHECK(f >= 0);
        CHECK(f <= 1 + 1e-12);
        CHECK(a.at("regions").empty() == (f == 0));
      }
    }
    std::cout << "n = " << n << ": " << queries.size() << " queries, " << errors
              << " errors, none/partial/full " << verdicts[0] << "/" << verdicts[1] << "/" << verdicts[2]
              << "\n";
    CHECK(errors < queries.size() / 2);
  }
}

TEST_CASE("bad visibility queries get an error naming the rule broken") {
  const Face a = simplex(3, 1, 0), b = simplex(3, 1, 1);
  const json good = visible_query(a, b, {});
  const auto with = [](json q, const std::string& key, const json& value) {
    q[key] = value;
    return q;
  };
  const auto without = [](json q, const std::string& key) {
    q.erase(key);
    return q;
  };
  const json fp = from_point_query({0.2, 0.2, 1}, a, {});
  const std::vector<std::pair<json, std::string>> bad{
      {without(good, "a"), "query.missing_member"},
      {without(good, "occluders"), "query.missing_member"},
      {with(good, "a", "triangle"), "face.array"},
      {with(good, "occluders", 3), "occluders.array"},
      {with(good, "occluders", json::array({5})), "face.array"},
      {with(good, "a", json::array()), "face.too_few_points"},
      {with(good, "b", Face{{0, 0, 1}, {1, 0, 1}}), "face.too_few_points"},
      {with(good, "b", Face{{0, 0, 1}, {1, 0, 1}, {2, 0, 1}}), "face.degenerate"},
      {with(good, "b", Face{{0, 0, 1}, {1, 0, 1}, {0, 1, 1}, {1, 1, 2}}), "face.not_planar"},
      {with(good, "b", Face{{0, 0}, {1, 0}}), "point.mixed_dimensions"},
      {with(good, "occluders", json::array({Face{{0, 0, 0.5}, {1, 0}, {0, 1, 0.5}}})),
       "point.mixed_dimensions"},
      {with(good, "a", Face{{0}, {1}}), "point.dimension"},
      {with(good, "a", json::array({json::array({0, 0, "x"})})), "point.number"},
      {without(fp, "point"), "query.missing_member"},
      {with(fp, "point", "P"), "point.array"},
      {with(fp, "point", Coords{0.2, 0.2, 0}), "point.in_face_plane"},
      {with(fp, "point", Coords{0.2, 0.2}), "point.mixed_dimensions"},
      {with(fp, "face", json::array({1, 2})), "point.array"},
      {with(fp, "occluders", json::object()), "occluders.array"},
  };
  std::vector<json> queries;
  for (const auto& [q, rule] : bad) queries.push_back(with(q, "id", static_cast<int>(queries.size())));
  queries.push_back(good);
  const auto answers = ask_all(queries);
  for (std::size_t i = 0; i < bad.size(); ++i) {
    INFO(queries[i].dump() << "\n -> " << answers[i].dump());
    CHECK(answers[i].value("rule", "") == bad[i].second);
    CHECK_FALSE(answers[i].value("error", "").empty());
    CHECK(answers[i]["id"] == i);
    CHECK(answers[i]["op"] == queries[i]["op"]);
  }
  CHECK(answers.back()["visibility"] == "full");
}
