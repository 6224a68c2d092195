// AdjacencyTest::for_each_adjacent (bit-sliced counts of common constraints,
// used by the split) must report exactly the pairs of the pair loop over
// adjacent(a, b), in the same order: on random incidences with one to three
// words of rays and of constraints, counts past the four counter planes,
// and every min_common the line spaces use (0 in early double-description
// steps, D - 2 up to 13) and beyond.
#include <catch2/catch.hpp>
#include <random>
#include <utility>
#include <vector>

#include "nvis/polytope/adjacency.hpp"

using namespace nvis;

TEST_CASE("for_each_adjacent reports the pair loop's adjacent pairs, in order") {
  std::mt19937 rng(13);
  for (const std::size_t vertices : {3u, 90u, 200u})
    for (const std::size_t facets : {5u, 36u, 70u, 130u})
      for (const double density : {0.2, 0.6, 0.95})
        for (const std::size_t min_common : {0u, 3u, 8u, 13u, 20u}) {
          std::bernoulli_distribution on_facet(density);
          std::vector<IndexSet> on(vertices, IndexSet(facets));
          for (auto& s : on)
            for (std::size_t f = 0; f < facets; ++f)
              if (on_facet(rng)) s.insert(f);
          std::vector<std::uint32_t> among;
          for (std::uint32_t v = 0; v < vertices; v += 1 + v % 3) among.push_back(v);
          AdjacencyTest pairwise(on, among, facets, min_common), batch(on, among, facets, min_common);
          std::vector<std::pair<std::size_t, std::size_t>> expect, got;
          for (std::size_t a = 0; a < among.size(); ++a)
            for (std::size_t b = a + 1; b < among.size(); ++b)
              if (pairwise.adjacent(a, b)) expect.emplace_back(a, b);
          batch.for_each_adjacent([&](std::size_t a, std::size_t b) { got.emplace_back(a, b); });
          INFO("vertices " << vertices << ", facets " << facets << ", density " << density << ", min_common "
                           << min_common);
          CHECK(got == expect);
        }
}

// for_each_adjacent_across (the split's crossing edges when a cone does not
// store its edges) must report exactly the adjacent pairs (a, b) with a in
// one mask and b in the other, each once, a from the first mask.
TEST_CASE("for_each_adjacent_across reports the adjacent pairs across two masks") {
  std::mt19937 rng(17);
  for (const std::size_t vertices : {2u, 70u, 150u})
    for (const double density : {0.3, 0.9})
      for (const std::size_t min_common : {0u, 4u, 13u}) {
        const std::size_t facets = 81;
        std::bernoulli_distribution on_facet(density);
        std::vector<IndexSet> on(vertices, IndexSet(facets));
        for (auto& s : on)
          for (std::size_t f = 0; f < facets; ++f)
            if (on_facet(rng)) s.insert(f);
        std::vector<std::uint32_t> all(vertices);
        for (std::uint32_t v = 0; v < vertices; ++v) all[v] = v;
        AdjacencyTest pairwise(on, all, facets, min_common), batch(on, all, facets, min_common);
        // Three classes, as the signs of a split: 0 in `from`, 1 in `to`, 2 in neither.
        std::vector<int> side(vertices);
        std::vector<std::uint64_t> from(batch.rays_words(), 0), to(batch.rays_words(), 0);
        for (std::size_t v = 0; v < vertices; ++v) {
          side[v] = static_cast<int>(rng() % 3);
          if (side[v] == 0) from[v / 64] |= std::uint64_t{1} << (v % 64);
          if (side[v] == 1) to[v / 64] |= std::uint64_t{1} << (v % 64);
        }
        std::vector<std::pair<std::size_t, std::size_t>> expect, got;
        for (std::size_t a = 0; a < vertices; ++a)
          for (std::size_t b = 0; b < vertices; ++b)
            if (side[a] == 0 && side[b] == 1 && pairwise.adjacent(a, b)) expect.emplace_back(a, b);
        batch.for_each_adjacent_across(from, to,
                                       [&](std::size_t a, std::size_t b) { got.emplace_back(a, b); });
        INFO("vertices " << vertices << ", density " << density << ", min_common " << min_common);
        CHECK(got == expect);
      }
}
