// The visibility structure (issue 5, section 5): BSP build time and node
// count against the number of occluders (random and clustered scenes,
// n = 2..5), node counts with and without each modelling option, the time
// per `visible` query (build + decision, as a from-scratch polygon-to-polygon
// query) and per `visible_region` query (one point on a prebuilt structure),
// per kernel. NVIS_VIS_BENCH_MAX caps the occluder counts (default 200).
#include <benchmark/benchmark.h>

#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "generators/inputs.hpp"
#include "nvis/kernels/kernels.hpp"
#include "nvis/visibility/region.hpp"
#include "nvis/visibility/visibility.hpp"

namespace {

using namespace nvis;

template <std::size_t n>
using Pts = std::vector<Point<n>>;

// A and B: unit boxes (n <= 3) or simplices (n >= 4) in x_(n-1) = 0 and 1.
template <std::size_t n>
Pts<n> end_face(double h) {
  Pts<n> out;
  if (n <= 3) {
    for (std::size_t m = 0; m < (std::size_t{1} << (n - 1)); ++m) {
      Point<n> p{};
      for (std::size_t i = 0; i + 1 < n; ++i) p[i] = (m >> i) & 1 ? 1.0 : 0.0;
      p[n - 1] = h;
      out.push_back(p);
    }
    return out;
  }
  Point<n> base{};
  base[n - 1] = h;
  out.push_back(base);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    auto p = base;
    p[i] = 1;
    out.push_back(p);
  }
  return out;
}

// Random simplices of radius 0.15 between the faces, centred uniformly over
// [-0.25, 1.25]^(n-1) (random) or around 3 cluster centres (clustered).
template <std::size_t n>
std::vector<Pts<n>> occluders(std::size_t m, bool clustered, std::uint64_t seed) {
  gen::Rng rng(seed);
  std::vector<Point<n>> centres;
  for (int c = 0; c < 3; ++c) {
    Point<n> p;
    for (std::size_t i = 0; i + 1 < n; ++i) p[i] = gen::uniform(rng, 0.2, 0.6);
    p[n - 1] = gen::uniform(rng, 0.3, 0.7);
    centres.push_back(p);
  }
  std::vector<Pts<n>> out;
  for (std::size_t k = 0; k < m; ++k) {
    Point<n> c;
    if (clustered) {
      c = centres[k % 3];
      for (auto& x : c) x += gen::uniform(rng, -0.1, 0.1);
    } else {
      for (std::size_t i = 0; i + 1 < n; ++i) c[i] = gen::uniform(rng, -0.25, 1.25);
      c[n - 1] = gen::uniform(rng, 0.1, 0.9);
    }
    Pts<n> f;
    for (std::size_t v = 0; v < n; ++v) {
      Point<n> p = c;
      for (auto& x : p) x += gen::uniform(rng, -0.15, 0.15);
      f.push_back(p);
    }
    out.push_back(f);
  }
  return out;
}

template <class K, std::size_t n>
void bm_build(benchmark::State& state, bool clustered, BuildOptions opt) {
  const auto occ = occluders<n>(static_cast<std::size_t>(state.range(0)), clustered, 42);
  const auto a = end_face<n>(0), b = end_face<n>(1);
  BuildStats st;
  for (auto _ : state) {
    auto s = build_visibility<K, n>(a, b, occ, opt);
    st = s.stats;
    benchmark::DoNotOptimize(s.nodes.data());
  }
  state.counters["inner"] = static_cast<double>(st.inner_nodes);
  state.counters["leaves"] = static_cast<double>(st.leaves);
  state.counters["culled"] = static_cast<double>(st.culled_empty + st.culled_shaft);
}

template <class K, std::size_t n>
void bm_visible(benchmark::State& state, bool clustered) {
  const auto occ = occluders<n>(static_cast<std::size_t>(state.range(0)), clustered, 42);
  const auto a = end_face<n>(0), b = end_face<n>(1);
  Visibility v = Visibility::Full;
  for (auto _ : state) v = visibility<K, n>(a, b, occ).visibility;
  state.SetLabel(std::string(to_string(v)));
}

template <class K, std::size_t n>
void bm_region(benchmark::State& state, bool clustered) {
  const auto occ = occluders<n>(static_cast<std::size_t>(state.range(0)), clustered, 42);
  const auto s = build_visibility<K, n>(end_face<n>(0), end_face<n>(1), occ);
  const RegionQuery<K, n> q(s);
  gen::Rng rng(7);
  std::vector<Point<n>> pts;
  for (int i = 0; i < 64; ++i) {
    Point<n> p{};
    double left = 1;
    for (std::size_t k = 0; k + 1 < n; ++k) left -= (p[k] = gen::uniform(rng, 0, n <= 3 ? 1.0 : left / 2));
    p[n - 1] = 1;
    pts.push_back(p);
  }
  std::size_t i = 0;
  double seen = 0;
  for (auto _ : state) seen += q.query(pts[i++ % pts.size()]).fraction;
  state.counters["inner"] = static_cast<double>(s.stats.inner_nodes);
  benchmark::DoNotOptimize(seen);
}

// Node counts with every option, and with each one off, printed as a table.
template <std::size_t n>
void option_table(std::size_t m) {
  const auto a = end_face<n>(0), b = end_face<n>(1);
  const char* names[] = {"all on", "cull off", "skip_uncut off", "prune off", "all off"};
  const BuildOptions opts[] = {{true, true, true}, {false, true, true}, {true, false, true}, {true, true, false},
                               {false, false, false}};
  for (bool clustered : {false, true}) {
    const auto occ = occluders<n>(m, clustered, 42);
    std::printf("options n=%zu m=%zu %s:", n, m, clustered ? "clustered" : "random");
    for (int i = 0; i < 5; ++i) {
      const auto s = build_visibility<Filtered, n>(a, b, occ, opts[i]);
      std::printf("  %s %zu/%zu", names[i], s.stats.inner_nodes, s.stats.empty_leaves);
    }
    std::printf("   (inner nodes / empty leaves)\n");
  }
}

template <class K, std::size_t n>
void register_all(std::int64_t max_occ) {
  const std::string k = K::name;
  for (bool clustered : {false, true}) {
    const std::string dist = clustered ? "clustered" : "random";
    const std::string tail = "/n=" + std::to_string(n) + "/" + dist + "/" + k;
    auto* b = benchmark::RegisterBenchmark(("build" + tail).c_str(),
                                           [clustered](benchmark::State& s) { bm_build<K, n>(s, clustered, {}); });
    auto* v = benchmark::RegisterBenchmark(("visible" + tail).c_str(),
                                           [clustered](benchmark::State& s) { bm_visible<K, n>(s, clustered); });
    auto* r = benchmark::RegisterBenchmark(("region" + tail).c_str(),
                                           [clustered](benchmark::State& s) { bm_region<K, n>(s, clustered); });
    for (std::int64_t m : {1, 10, 50, 100, 200})
      if (m <= max_occ) {
        b->Arg(m);
        v->Arg(m);
        r->Arg(m);
      }
    b->Unit(benchmark::kMillisecond);
    v->Unit(benchmark::kMillisecond);
    r->Unit(benchmark::kMicrosecond);
  }
}

}  // namespace

int main(int argc, char** argv) {
  const auto cap = static_cast<std::int64_t>(gen::env_u64("NVIS_VIS_BENCH_MAX", 200));
  // Without skip_uncut every visible leaf gets every hyperplane, so the
  // plain tree grows multiplicatively: small scenes only.
  option_table<2>(std::min<std::int64_t>(cap, 6));
  option_table<3>(std::min<std::int64_t>(cap, 6));
  option_table<4>(std::min<std::int64_t>(cap, 3));
  std::fflush(stdout);
  register_all<Filtered, 3>(cap);
  register_all<Double, 3>(cap);
  register_all<Exact, 3>(std::min<std::int64_t>(cap, 50));
  register_all<Filtered, 2>(cap);
  register_all<Filtered, 4>(std::min<std::int64_t>(cap, 50));
  register_all<Filtered, 5>(std::min<std::int64_t>(cap, 10));
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
}
