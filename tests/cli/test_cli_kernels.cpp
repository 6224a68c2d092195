// The kernel choice: --kernel, the per-query "kernel" that overrides it, and
// the protocol's promise that `filtered` and `exact` answer every query alike
// (random, integer-grid and near-degenerate inputs; errors included).
#include <catch2/catch.hpp>

#include <cmath>
#include <iostream>
#include <random>

#include "process.hpp"
#include "queries.hpp"

using namespace nvis_test;

namespace {

// A side query on which the double and exact kernels disagree, so that the
// kernel actually used can be observed. It is searched for among
// near-collinear triples (points of y = a x rounded to doubles) rather than
// written down, since it depends on how Double evaluates the determinant.
struct Witness {
  json query;
  int exact_sign, double_sign;
};

Witness kernel_witness() {
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> slope(0.1, 10), abscissa(0, 1);
  std::vector<json> candidates;
  for (int i = 0; i < 300; ++i) {
    const double a = slope(random);
    auto point = [&] {
      const double x = abscissa(random);
      return Coords{x, a * x};
    };
    candidates.push_back(side_query(point(), point(), {point()}));
  }
  std::vector<std::string> lines;
  for (const auto& c : candidates)
    for (const char* kernel : {"exact", "double"}) lines.push_back(with_kernel(c, kernel).dump());
  const auto answers = query_lines(lines);
  REQUIRE(answers.size() == lines.size());
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    const json exact = json::parse(answers[2 * i]), dbl = json::parse(answers[2 * i + 1]);
    if (exact.contains("sign") && dbl.contains("sign") && exact["sign"] != dbl["sign"])
      return {candidates[i], exact["sign"].get<int>(), dbl["sign"].get<int>()};
  }
  FAIL("no near-collinear query on which double and exact disagree: cannot observe the kernel");
  return {};
}

int sign_with(const std::vector<std::string>& args, const json& query) {
  return json::parse(query_lines({query.dump()}, args).at(0)).at("sign").get<int>();
}

Coords random_point(std::mt19937_64& random, std::size_t n, bool grid) {
  std::uniform_real_distribution<double> real(-1, 1);
  std::uniform_int_distribution<int> integer(-2, 2);
  Coords p(n);
  for (auto& x : p) x = grid ? integer(random) : real(random);
  return p;
}

// A face in the hyperplane x_n = c + sum of a_i x_i (integer a_i, so grid
// faces stay exactly planar), with n..n+2 points.
std::vector<Coords> random_face(std::mt19937_64& random, std::size_t n, bool grid) {
  std::uniform_int_distribution<int> slope(-1, 1), extra(0, 2);
  std::vector<int> a(n - 1);
  for (auto& x : a) x = grid ? slope(random) : 0;
  const double c = grid ? 0 : std::uniform_real_distribution<double>(-1, 1)(random);
  std::vector<Coords> face(n + extra(random));
  for (auto& v : face) {
    v = random_point(random, n, grid);
    v[n - 1] = c;
    for (std::size_t i = 0; i + 1 < n; ++i) v[n - 1] += a[i] * v[i];
  }
  return face;
}

// A line through a face vertex: exactly for grid points (the vertex is the
// midpoint of p and q), else within about 2^-40 of it.
std::pair<Coords, Coords> line_at_vertex(std::mt19937_64& random, const Coords& vertex, bool grid) {
  const Coords q = random_point(random, vertex.size(), grid);
  Coords p(vertex.size());
  for (std::size_t i = 0; i < p.size(); ++i) p[i] = 2 * vertex[i] - q[i];
  if (!grid) p[0] += std::ldexp(1.0, -40);
  return {p, q};
}

std::vector<json> random_queries(std::size_t n, std::size_t per_kind) {
  std::mt19937_64 random(1000 + n);
  std::vector<json> queries;
  for (std::size_t i = 0; i < per_kind; ++i) {
    for (const bool grid : {false, true}) {
      std::vector<Coords> flat;
      for (std::size_t k = 0; k + 1 < n; ++k) flat.push_back(random_point(random, n, grid));
      queries.push_back(side_query(random_point(random, n, grid), random_point(random, n, grid), flat));
      const auto face = random_face(random, n, grid);
      queries.push_back(stabs_query(random_point(random, n, grid), random_point(random, n, grid), face));
      const auto [p, q] = line_at_vertex(random, face[0], grid);
      queries.push_back(stabs_query(p, q, face));
    }
  }
  return queries;
}

}  // namespace

TEST_CASE("the default kernel is filtered, --kernel sets it, a query's kernel overrides both") {
  const Witness w = kernel_witness();
  INFO(w.query.dump());
  CHECK(sign_with({}, w.query) == w.exact_sign);
  CHECK(sign_with({"--kernel", "exact"}, w.query) == w.exact_sign);
  CHECK(sign_with({"--kernel", "double"}, w.query) == w.double_sign);
  CHECK(sign_with({"--kernel", "double"}, with_kernel(w.query, "filtered")) == w.exact_sign);
  CHECK(sign_with({"--kernel", "exact"}, with_kernel(w.query, "double")) == w.double_sign);
}

TEST_CASE("an unknown --kernel is refused before any input is read") {
  const RunResult r = run_nvis({"query", "--kernel", "mpfr"}, side_query({0, 0}, {1, 0}, {{0, 1}}).dump() + "\n");
  CHECK(r.exit_code != 0);
  CHECK(r.output.empty());
  CHECK(r.errors.find("--kernel") != std::string::npos);
}

TEST_CASE("filtered and exact give identical answers on random, grid and near-degenerate queries") {
  for (std::size_t n = 2; n <= 5; ++n) {
    const auto queries = random_queries(n, 40);
    std::vector<std::string> lines;
    for (const auto& q : queries)
      for (const char* kernel : {"filtered", "exact", "double"}) lines.push_back(with_kernel(q, kernel).dump());
    const auto answers = query_lines(lines);
    REQUIRE(answers.size() == lines.size());
    std::size_t double_wrong = 0, errors = 0, boundary = 0;
    for (std::size_t i = 0; i < answers.size(); i += 3) {
      INFO(lines[i]);
      CHECK(answers[i] == answers[i + 1]);
      double_wrong += answers[i + 2] != answers[i];
      errors += answers[i].find("\"error\"") != std::string::npos;
      boundary += answers[i].find("boundary") != std::string::npos || answers[i].find("\"sign\":0") != std::string::npos;
    }
    std::cout << "n = " << n << ": " << queries.size() << " queries, " << errors << " errors, " << boundary
              << " degenerate answers, double differs on " << double_wrong << "\n";
    CHECK(boundary > 0);  // the grid cases really are degenerate
  }
}
