// The fixed cost of a small `visible` query from scratch, n = 3: the median
// over scenes of each scene's median time (of --reps calls), by number of
// occluders, for three families of small scenes:
//  - fuzz: the fuzz harness's scenes (fuzz/nvis_fuzz/gen_scenes.hpp): dyadic
//    faces sharing points, touching or cutting each other's planes, with
//    occluders between, touching, coplanar or overlapping;
//  - squares: two unit squares one apart, B shifted by up to 1/2, random
//    triangles between them, partly outside the shaft;
//  - tilted: tilted boxes and random simplices spread over and beside the
//    shaft (testing/include/nvis/testing/prepass_scenes.hpp).
// Answers and refusals are counted per row (none/partial/full/refused).
//
//   bench_small_queries [--scenes N] [--reps R] [--kernel filtered|exact]
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "nvis/kernels/kernels.hpp"
#include "nvis/testing/prepass_scenes.hpp"
#include "nvis/visibility/visibility.hpp"
#include "nvis_fuzz/scene_generators.hpp"

namespace {

using P = nvis::Point<3>;
using Scene = vis_test::Scene<3>;

Scene fuzz_scene(std::uint64_t index) {
  auto p = nvis::fuzz::fuzz_point_scene<3>(1000003u + index);
  return Scene{std::move(p.a), std::move(p.b), std::move(p.occ)};
}

Scene squares_scene(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0, 1), h(0.2, 0.8);
  const double ox = 0.5 * u(rng), oy = 0.5 * u(rng);
  Scene s{{P{{0, 0, 0}}, P{{1, 0, 0}}, P{{1, 1, 0}}, P{{0, 1, 0}}},
          {P{{ox, oy, 1}}, P{{ox + 1, oy, 1}}, P{{ox + 1, oy + 1, 1}}, P{{ox, oy + 1, 1}}},
          {}};
  const int m = static_cast<int>(u(rng) * 4);
  for (int k = 0; k < m; ++k) {
    const double z = h(rng);
    std::vector<P> t;
    for (int i = 0; i < 3; ++i) t.push_back(P{{1.5 * u(rng) - 0.25, 1.5 * u(rng) - 0.25, z}});
    s.occ.push_back(t);
  }
  return s;
}

struct Row {
  std::vector<double> us;  // per-scene medians
  int answers[4] = {0, 0, 0, 0};
};

// The scene's median time in microseconds; its answer (3: refused).
template <class K>
double time_scene(const Scene& s, int reps, int& answer) {
  std::vector<double> t;
  for (int r = 0; r < reps; ++r) {
    const auto start = std::chrono::steady_clock::now();
    try {
      answer = static_cast<int>(nvis::visibility<K, 3>(s.a, s.b, s.occ).visibility);
    } catch (const nvis::Error&) {
      answer = 3;
    }
    t.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count());
  }
  std::nth_element(t.begin(), t.begin() + t.size() / 2, t.end());
  return t[t.size() / 2];
}

const char* group(std::size_t occluders) {
  return occluders <= 1 ? "0-1" : (occluders <= 5 ? "2-5" : "6+");
}

template <class K>
void run(const std::string& family, const std::vector<Scene>& scenes, int reps) {
  std::map<std::string, Row> rows;
  for (const auto& s : scenes) {
    int answer = 3;
    Row& row = rows[std::to_string(s.occ.size()) + " (" + group(s.occ.size()) + ")"];
    row.us.push_back(time_scene<K>(s, reps, answer));
    ++row.answers[answer];
  }
  for (auto& [occ, row] : rows) {
    std::sort(row.us.begin(), row.us.end());
    std::printf("| %s | %s | %zu | %.1f | %.1f | %d/%d/%d/%d |\n", family.c_str(), occ.c_str(), row.us.size(),
                row.us[row.us.size() / 2], row.us[row.us.size() * 9 / 10], row.answers[0], row.answers[1],
                row.answers[2], row.answers[3]);
  }
}

template <class K>
void run_all(std::size_t count, int reps) {
  std::vector<Scene> fuzz, squares, tilted;
  std::mt19937_64 rng(7);
  nvis::gen::Rng trng(11);
  for (std::size_t i = 0; i < count; ++i) {
    fuzz.push_back(fuzz_scene(i));
    squares.push_back(squares_scene(rng));
    tilted.push_back(
        vis_test::random_scene<3>(trng, static_cast<std::size_t>(nvis::gen::uniform_int(trng, 0, 3))));
  }
  std::printf("| family | occluders | scenes | median µs | p90 µs | none/partial/full/refused |\n");
  std::printf("| --- | --- | ---: | ---: | ---: | --- |\n");
  run<K>("fuzz", fuzz, reps);
  run<K>("squares", squares, reps);
  run<K>("tilted", tilted, reps);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"The fixed cost of small n = 3 visible queries from scratch"};
  std::size_t scenes = 600;
  int reps = 5;
  std::string kernel = "filtered";
  app.add_option("--scenes", scenes, "scenes per family")->check(CLI::PositiveNumber);
  app.add_option("--reps", reps, "calls per scene (its median is kept)")->check(CLI::PositiveNumber);
  app.add_option("--kernel", kernel, "filtered or exact")->check(CLI::IsMember({"filtered", "exact"}));
  CLI11_PARSE(app, argc, argv);
  if (kernel == "exact")
    run_all<nvis::Exact>(scenes, reps);
  else
    run_all<nvis::Filtered>(scenes, reps);
}
