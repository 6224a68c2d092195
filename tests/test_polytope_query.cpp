// The protocol's promise for the polytope ops: `nvis query`
// answers `minimal_polytope` and `split` identically with the `exact` and
// `filtered` kernels (vertex counts and f-vectors of every piece and part, or
// the same error). Driven through the query library's answer_line, the
// function the command streams every line through, n = 2..5; at n = 5 (a
// [slow] case) the standard 4-simplices only: a random pair's polytope has
// 5.5 million faces, and its split parts nearly as many.
#include <catch2/catch.hpp>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <vector>

#include "query/answer.hpp"

namespace {

using json = nlohmann::json;
using Coords = std::vector<double>;
using nvis::query::Kernel;

// A simplex in the hyperplane x_n = height; grid points (small integers,
// many exact degeneracies) or random dyadic ones.
std::vector<Coords> simplex(std::mt19937_64& rng, std::size_t n, double height, bool grid) {
  std::uniform_int_distribution<int> integer(-2, 2);
  std::uniform_int_distribution<int> dyadic(-1024, 1024);
  std::vector<Coords> f(n);
  for (auto& p : f) {
    p.resize(n);
    for (std::size_t i = 0; i + 1 < n; ++i) p[i] = grid ? integer(rng) : dyadic(rng) / 512.0;
    p[n - 1] = height;
  }
  return f;
}

// Face pairs of every configuration: parallel (regular), a shared vertex and
// a shared facet of the faces' boundary (boundary; the latter not pointed),
// and B standing across A's hyperplane (interior).
// The standard simplex conv(0, e_1, ..., e_(n-1)) at x_n = height.
std::vector<Coords> standard_simplex(std::size_t n, double height) {
  std::vector<Coords> f(n, Coords(n, 0));
  for (std::size_t i = 0; i < n; ++i) {
    if (i > 0) f[i][i - 1] = 1;
    f[i][n - 1] = height;
  }
  return f;
}

std::vector<std::pair<std::vector<Coords>, std::vector<Coords>>> face_pairs(std::mt19937_64& rng,
                                                                            std::size_t n, bool grid) {
  std::vector<std::pair<std::vector<Coords>, std::vector<Coords>>> out;
  auto a = simplex(rng, n, 0, grid), b = simplex(rng, n, 1, grid);
  if (n == 5) a = standard_simplex(n, 0), b = standard_simplex(n, 1);
  out.emplace_back(a, b);
  auto shared = b;
  shared[0] = a[0];
  out.emplace_back(a, shared);
  auto across = b;
  for (std::size_t i = 0; i + 1 < n; ++i) across[i] = a[i];
  out.emplace_back(a, across);
  auto wall = b;
  wall[0][n - 1] = -1;
  out.emplace_back(a, wall);
  return out;
}

// Flats for the split: random points, and points that are vertices of the
// faces (the hyperplane then holds generators a_i ^ b_j exactly).
std::vector<std::vector<Coords>> flats(std::mt19937_64& rng, std::size_t n, const std::vector<Coords>& a,
                                       const std::vector<Coords>& b) {
  std::uniform_real_distribution<double> real(-1, 2);
  std::vector<std::vector<Coords>> out;
  std::vector<Coords> random(n - 1, Coords(n)), through(n - 1, Coords(n));
  for (auto& p : random)
    for (auto& x : p) x = real(rng);
  out.push_back(random);
  for (std::size_t i = 0; i + 1 < n; ++i) through[i] = i % 2 ? b[i % b.size()] : a[i % a.size()];
  if (n == 2) through[0] = a[0];
  out.push_back(through);
  return out;
}

std::string ask(const json& q, Kernel k) {
  return nvis::query::answer_line(q.dump(), k);
}

// The queries of every pair and flat, answered by both kernels.
void check_alike(std::size_t n, bool grid) {
  std::mt19937_64 rng(300 + n + (grid ? 10 : 0));
  std::size_t answered = 0, parts = 0;
  auto pairs = face_pairs(rng, n, grid);
  if (n == 5) pairs.resize(2);
  for (const auto& [a, b] : pairs) {
    const json mp = {{"op", "minimal_polytope"}, {"a", a}, {"b", b}};
    const std::string e = ask(mp, Kernel::Exact);
    INFO(mp.dump());
    CHECK(ask(mp, Kernel::Filtered) == e);
    answered += e.find("\"error\"") == std::string::npos;
    for (const auto& flat : flats(rng, n, a, b)) {
      const json sq = {{"op", "split"}, {"a", a}, {"b", b}, {"flat", flat}};
      const std::string se = ask(sq, Kernel::Exact);
      INFO(sq.dump());
      CHECK(ask(sq, Kernel::Filtered) == se);
      parts += se.find("\"positive\":{") != std::string::npos;
    }
  }
  CHECK(answered >= 2);  // the pairs are polytopes, not errors
  CHECK(parts >= 1);     // and some splits really cut
}

}  // namespace

TEST_CASE("nvis query: minimal_polytope and split answer alike with exact and filtered, n = 2..4") {
  for (std::size_t n = 2; n <= 4; ++n)
    for (const bool grid : {false, true}) check_alike(n, grid);
}

// The standard 4-simplices (80 facets, 573,398 faces) in a regular and a
// shared-vertex pair: 5 s of f-vectors, mostly the split parts'.
TEST_CASE("nvis query: minimal_polytope and split answer alike with exact and filtered, n = 5", "[slow]") {
  check_alike(5, true);
}
