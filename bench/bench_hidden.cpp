// Hidden polygon-to-polygon queries in 3-space: the
// Haumont-Makinen-Nirenstein anchor (EGSR 2005) is 6.6 ms per hidden and
// 4.3 ms per visible query on a 26,000-triangle city scene. The scenes are
// walls of many triangles between two unit squares, their answers known by
// construction (testing/include/nvis/testing/walls.hpp): a tiled wall (tiles sharing
// edges), a staggered wall (tiles overlapping at random depths), a wall of
// windows with wide, overlapping plates behind (hidden: a holed wall in
// front of a closed layer) and with narrow ones (partial, through oblique lines the
// pre-pass's samples miss). For g x g tiles, per kernel: the occluders and
// how many the shaft admits, the full tree's inner nodes, the verdict, and
// the CPU time of the lazy `visible` query (the from-scratch query of
// `nvis query`) and of the full build and its decision, each the median per
// call over batches (bench/common/cpu_time.hpp), each configuration in a
// child limited to NVIS_HIDDEN_BENCH_BUDGET CPU seconds (default 10).
// NVIS_HIDDEN_BENCH_MAX_G caps g (default 8), NVIS_HIDDEN_BENCH_TABLE=0
// skips the table. Then Google Benchmark timings of the lazy query on the
// g = 4 walls, per kernel (`hidden/<wall>/<kernel>`).
#include <benchmark/benchmark.h>

#include <cstdio>
#include <string>
#include <vector>

#include "common/cpu_time.hpp"
#include "nvis/instances.hpp"
#include "nvis/kernels/kernels.hpp"
#include "nvis/testing/walls.hpp"
#include "nvis/visibility/visibility.hpp"

namespace {

using namespace nvis;
using namespace nvis::bench;

struct HiddenRow {
  double lazy = 0, full = 0;
  std::size_t admitted = 0, inner = 0;
  char verdict[64] = {};
};

std::vector<gen::Triangle> wall(int family, int g) {
  switch (family) {
    case 0:
      return gen::tiled_wall(g);
    case 1:
      return gen::staggered_wall(g, 0.125, std::uint64_t(g));
    case 2:
      return gen::windowed_wall(g, 0.25);
    default:
      return gen::windowed_wall(g, 1.5 / g / 6);
  }
}

const char* family_name(int family) {
  static const char* names[] = {"tiled", "staggered", "windows, wide plates", "windows, narrow plates"};
  return names[family];
}

template <class K>
void measure_into(HiddenRow& row, const std::vector<gen::Triangle>& occ, double budget) {
  const auto a = gen::unit_square(0), b = gen::unit_square(1);
  std::size_t runs = 0;
  Visibility lazy = Visibility::Full, full = Visibility::Full;
  row.lazy = cpu_per_call([&] { lazy = visibility<K, 3>(a, b, occ).visibility; }, budget / 3, runs);
  row.full = cpu_per_call([&] { full = visibility(build_visibility<K, 3>(a, b, occ)).visibility; },
                          budget / 3, runs);
  const auto s = build_visibility<K, 3>(a, b, occ);
  row.inner = s.stats.inner_nodes;
  row.admitted = occ.size() - s.stats.culled_empty - s.stats.culled_shaft;
  const std::string v =
      lazy == full ? std::string(to_string(full))
                   : "lazy " + std::string(to_string(lazy)) + " != full " + std::string(to_string(full));
  std::snprintf(row.verdict, sizeof row.verdict, "%s", v.c_str());
}

// A row, or its error's rule (Double's rounding can make a hull collapse).
template <class K>
HiddenRow measure(const std::vector<gen::Triangle>& occ, double budget) {
  HiddenRow row;
  try {
    measure_into<K>(row, occ, budget);
  } catch (const Error& e) {
    std::snprintf(row.verdict, sizeof row.verdict, "error `%s`", e.rule().c_str());
  }
  return row;
}

template <class K>
void family_rows(int family, int max_g, double budget) {
  for (int g : {2, 3, 4, 6, 8}) {
    if (g > max_g) break;
    const auto occ = wall(family, g);
    std::string why;
    const auto row = in_child<HiddenRow>([&] { return measure<K>(occ, budget); }, budget, why);
    std::printf("| %s | %d | %s | %zu |", family_name(family), g, K::name, occ.size());
    if (!row || std::string(row->verdict).starts_with("error")) {
      std::printf(" %s | | | | |\n", row ? row->verdict : why.c_str());
      std::fflush(stdout);
      break;
    }
    std::printf(" %zu | %zu | %s | %s | %s |\n", row->admitted, row->inner, row->verdict,
                time_text(row->lazy).c_str(), time_text(row->full).c_str());
    std::fflush(stdout);
  }
}

template <class K>
void bm_hidden(benchmark::State& state, int family) {
  const auto occ = wall(family, 4);
  const auto a = gen::unit_square(0), b = gen::unit_square(1);
  Visibility v = Visibility::Full;
  for (auto _ : state) v = visibility<K, 3>(a, b, occ).visibility;
  state.SetLabel(std::string(to_string(v)));
}

template <class K>
void register_family(int family) {
  static const char* tags[] = {"tiled", "staggered", "windows_wide", "windows_narrow"};
  benchmark::RegisterBenchmark((std::string("hidden/") + tags[family] + "/" + K::name).c_str(),
                               [family](benchmark::State& s) { bm_hidden<K>(s, family); })
      ->Unit(benchmark::kMillisecond);
}

void table() {
  const double budget = static_cast<double>(gen::env_u64("NVIS_HIDDEN_BENCH_BUDGET", 10));
  const int max_g = static_cast<int>(gen::env_u64("NVIS_HIDDEN_BENCH_MAX_G", 8));
  std::printf("hidden walls, n = 3; CPU time per call (median), each configuration capped at %s\n",
              time_text(budget).c_str());
  std::printf(
      "| wall | g | kernel | occluders | admitted | inner nodes | verdict | lazy `visible` | full build + "
      "decision |\n");
  std::printf("| --- | ---: | --- | ---: | ---: | ---: | --- | ---: | ---: |\n");
  for (int family = 0; family < 4; ++family) {
    family_rows<Double>(family, max_g, budget);
    family_rows<Filtered>(family, max_g, budget);
    family_rows<Exact>(family, max_g, budget);
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (gen::env_u64("NVIS_HIDDEN_BENCH_TABLE", 1) != 0) table();
  for (int family = 0; family < 4; ++family) {
    register_family<Double>(family);
    register_family<Filtered>(family);
    register_family<Exact>(family);
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
}
