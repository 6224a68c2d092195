// `nvis-node-counts SCENE.json STRIDE`: BSP node counts of the exact
// method's (light, receiver) structures with and without each of the
// builder's economies (BuildOptions, bsp.hpp), for every STRIDE-th receiver
// of the scene, for the table of docs/visibility.md ("Node counts with and
// without pruning"). Candidates are the faces whose boxes meet the shaft's
// box (occluder_index.hpp), without the shaft-plane prefilter, so that
// "cull off" shows what the visibility layer's own culling saves.
#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "nvis/instances.hpp"
#include "nvis/kernels/kernels.hpp"
#include "nvis/visibility/tree/build.hpp"
#include "shadows/exact_pairs.hpp"
#include "shadows/occluder_index.hpp"
#include "shadows/scene/load.hpp"

namespace {

using namespace nvis;

struct Row {
  const char* name;
  BuildOptions options;
};

std::vector<shadows::Points3> box_candidates(const scene::Scene& s, const shadows::OccluderIndex& index,
                                             std::size_t receiver) {
  shadows::Box box = shadows::Box::of(s.lights[0].vertices);
  box.extend(shadows::Box::of(s.faces[receiver].vertices));
  std::vector<std::uint32_t> ids;
  index.query(box, ids);
  std::vector<shadows::Points3> out;
  for (const std::uint32_t i : ids)
    if (i != receiver) out.push_back(shadows::points_of(s.faces[i].vertices));
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"nvis-node-counts: BSP inner nodes with and without each of the builder's economies"};
  std::string file;
  std::size_t stride = 1;
  app.add_option("scene", file, "scene file")->required();
  app.add_option("stride", stride, "build every STRIDE-th (light, receiver) pair")
      ->required()
      ->check(CLI::PositiveNumber);
  CLI11_PARSE(app, argc, argv);
  const scene::Scene s = scene::load_scene(file);
  const shadows::OccluderIndex index(s.faces);
  const Row rows[] = {{"all on", {}},
                      {"cull off", {false, true, true, true}},
                      {"skip_uncut off", {true, false, true, true}},
                      {"prune off", {true, true, false, true}},
                      {"order off", {true, true, true, false}}};
  std::printf("| options | pairs | occluder candidates | inner nodes | leaves | build CPU [s] |\n");
  std::printf("| --- | ---: | ---: | ---: | ---: | ---: |\n");
  for (const Row& row : rows) {
    std::size_t pairs = 0, candidates = 0, inner = 0, leaves = 0;
    const auto start = std::clock();
    for (std::size_t r = 0; r < s.faces.size(); r += stride) {
      if (!shadows::shaft_nonempty(s.lights[0], s.faces[r].vertices)) continue;
      const auto occ = box_candidates(s, index, r);
      const auto v = build_visibility<Filtered, 3>(shadows::points_of(s.lights[0].vertices),
                                                   shadows::points_of(s.faces[r].vertices), occ, row.options);
      ++pairs;
      candidates += occ.size();
      inner += v.stats.inner_nodes;
      leaves += v.stats.leaves;
    }
    const double cpu = double(std::clock() - start) / CLOCKS_PER_SEC;
    std::printf("| %s | %zu | %zu | %zu | %zu | %.2f |\n", row.name, pairs, candidates, inner, leaves, cpu);
    std::fflush(stdout);
  }
  return 0;
}
