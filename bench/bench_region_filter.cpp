// The from-point query in 3-space with and without its interval filter
// (visibility/region/region_filter.hpp): a light quad over a receiver, under a
// triangulated g x g grid of occluders at three heights with random holes,
// whose triangles share edges and vertices like a mesh's (the concurrent
// lines that make exact signs). "descent" is the same query with the filter
// off, the kernel's own descent; both give the same pieces
// (tests/test_region_filter.cpp). Counters: signs per query decided on
// intervals and exactly.
#include <benchmark/benchmark.h>

#include <random>

#include "nvis/instances.hpp"
#include "nvis/kernels/kernels.hpp"
#include "nvis/visibility/region/region.hpp"
#include "nvis/visibility/tree/build.hpp"

namespace {

using Pts = std::vector<nvis::Point<3>>;

std::vector<Pts> mesh(int g) {
  std::mt19937_64 rng(3);
  std::bernoulli_distribution keep(0.5);
  std::vector<Pts> occ;
  const double d = 1.0 / g;
  for (int i = 0; i < g; ++i)
    for (int j = 0; j < g; ++j) {
      const double x = d * i, y = d * j, h = 1.0 + 0.05 * ((i + j) % 3);
      if (keep(rng)) occ.push_back({{x, y, h}, {x + d, y, h}, {x + d, y + d, h}});
      if (keep(rng)) occ.push_back({{x, y, h}, {x + d, y + d, h}, {x, y + d, h}});
    }
  return occ;
}

template <class K>
void region_query(benchmark::State& state, bool filter) {
  const Pts A = {{0.3, 0.3, 2}, {0.7, 0.3, 2}, {0.7, 0.7, 2}, {0.3, 0.7, 2}};
  const Pts B = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  const auto s = nvis::build_visibility<K, 3>(A, B, mesh(int(state.range(0))));
  const nvis::RegionQuery<K, 3> q(s, false, filter);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0, 1);
  nvis::filter_stats() = {};
  double fraction = 0;
  for (auto _ : state) {
    const auto r = q.query(nvis::Point<3>{u(rng), u(rng), 0});
    fraction += r.fraction;
    benchmark::DoNotOptimize(r);
  }
  const auto& st = nvis::filter_stats();
  const double n = double(state.iterations());
  state.counters["inner_nodes"] = double(s.stats.inner_nodes);
  state.counters["interval_signs"] = double(st.interval_hits) / n;
  state.counters["exact_signs"] = double(st.exact_calls) / n;
  state.counters["mean_fraction"] = fraction / n;
}

void filter_filtered(benchmark::State& s) {
  region_query<nvis::Filtered>(s, true);
}
void descent_filtered(benchmark::State& s) {
  region_query<nvis::Filtered>(s, false);
}
void filter_exact(benchmark::State& s) {
  region_query<nvis::Exact>(s, true);
}
void descent_exact(benchmark::State& s) {
  region_query<nvis::Exact>(s, false);
}

}  // namespace

BENCHMARK(filter_filtered)->Arg(4)->Arg(6)->Arg(10)->Unit(benchmark::kMicrosecond);
BENCHMARK(descent_filtered)->Arg(4)->Arg(6)->Arg(10)->Unit(benchmark::kMicrosecond);
BENCHMARK(filter_exact)->Arg(4)->Arg(6)->Unit(benchmark::kMicrosecond);
BENCHMARK(descent_exact)->Arg(4)->Arg(6)->Unit(benchmark::kMicrosecond);
BENCHMARK_MAIN();
