// The visibility structure.
//
// 1. Node counts with and without each modelling option (a table).
// 2. The sweep (a table): BSP build time and node count against the number
//    of occluders 1 .. 200, random and clustered scenes, n = 2..5, per
//    kernel, with the time of the `visible` decision on the built tree
//    (build + decision is a from-scratch polygon-to-polygon query, the
//    Haumont-Makinen-Nirenstein anchor) and the median time of one
//    `visible_region` query. Each configuration runs in a child process
//    under a CPU-time limit (setrlimit), so one that would take longer is
//    reported "exceeded" instead of hanging the run; larger counts of the
//    same family are then not tried.
// 3. Google Benchmark timings of `visible` (lazy, with the sampled pre-pass
//    of sampled.hpp), `visible_full` (the whole tree, then its decision) and
//    `visible_region` at small counts (statistics for the microsecond-scale
//    queries).
// 4. The lazy table (printed before the sweep): n = 3 (or the digits of
//    NVIS_VIS_BENCH_LAZY_DIMS; Exact only at n = 3), 1 .. 50 occluders,
//    random and clustered, Filtered and Exact, the lazy query against the
//    full build on the same scenes (seeds 1 .. NVIS_VIS_BENCH_SEEDS, default 10), with
//    how many of them the pre-pass answered (partial by two lines, or full
//    by blocked.hpp, without a tree).
//
// Environment: NVIS_VIS_BENCH_MAX caps the occluder counts (default 200),
// NVIS_VIS_BENCH_BUDGET is the CPU seconds per configuration (default 20),
// NVIS_VIS_BENCH_DIMS the dimensions of the sweep (digits, default "2345"),
// NVIS_VIS_BENCH_SWEEP=0 skips the sweep, NVIS_VIS_BENCH_OPTIONS=0 the
// option table, NVIS_VIS_BENCH_LAZY=0 the lazy table.
#include <benchmark/benchmark.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <exception>
#include <random>
#include <string>
#include <vector>

#include "common/cpu_time.hpp"
#include "nvis/instances.hpp"
#include "nvis/kernels/kernels.hpp"
#include "nvis/testing/inputs.hpp"
#include "nvis/visibility/region/region.hpp"
#include "nvis/visibility/visibility.hpp"

namespace {

using namespace nvis;
using namespace nvis::bench;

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

// Points of B (x_(n-1) = 1 inside the box or simplex), for region queries.
template <std::size_t n>
std::vector<Point<n>> points_on_b(std::size_t count) {
  gen::Rng rng(7);
  std::vector<Point<n>> pts;
  for (std::size_t i = 0; i < count; ++i) {
    Point<n> p{};
    double left = 1;
    for (std::size_t k = 0; k + 1 < n; ++k) left -= (p[k] = gen::uniform(rng, 0, n <= 3 ? 1.0 : left / 2));
    p[n - 1] = 1;
    pts.push_back(p);
  }
  return pts;
}

template <class K, std::size_t n>
void bm_visible(benchmark::State& state, bool clustered) {
  const auto occ = occluders<n>(static_cast<std::size_t>(state.range(0)), clustered, 42);
  const auto a = end_face<n>(0), b = end_face<n>(1);
  Visibility v = Visibility::Full;
  for (auto _ : state) v = visibility<K, n>(a, b, occ).visibility;
  state.SetLabel(std::string(to_string(v)));
}

// The same query without the pre-pass: the whole tree, then its decision.
template <class K, std::size_t n>
void bm_visible_full(benchmark::State& state, bool clustered) {
  const auto occ = occluders<n>(static_cast<std::size_t>(state.range(0)), clustered, 42);
  const auto a = end_face<n>(0), b = end_face<n>(1);
  Visibility v = Visibility::Full;
  for (auto _ : state) v = visibility(build_visibility<K, n>(a, b, occ)).visibility;
  state.SetLabel(std::string(to_string(v)));
}

template <class K, std::size_t n>
void bm_region(benchmark::State& state, bool clustered) {
  const auto occ = occluders<n>(static_cast<std::size_t>(state.range(0)), clustered, 42);
  const auto s = build_visibility<K, n>(end_face<n>(0), end_face<n>(1), occ);
  const RegionQuery<K, n> q(s);
  const auto pts = points_on_b<n>(64);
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
  const BuildOptions opts[] = {{true, true, true},
                               {false, true, true},
                               {true, false, true},
                               {true, true, false},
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

// What a child reports through its pipe.
struct SweepRow {
  double build = 0, decision = 0, region = 0;  // CPU seconds (medians)
  std::size_t inner = 0, leaves = 0, culled = 0, builds = 0;
  char verdict[64] = {};
};

// One configuration, measured in the child: the build, the decision on the
// built tree, and a region query (cycling over 32 points of B), each
// given at most a quarter of the budget for repetitions.
template <class K, std::size_t n>
SweepRow sweep_one(std::size_t m, bool clustered, double budget) {
  SweepRow row;
  const auto occ = occluders<n>(m, clustered, 42);
  const auto a = end_face<n>(0), b = end_face<n>(1);
  std::optional<VisibilityStructure<K, n>> s;
  row.build = cpu_per_call([&] { s.emplace(build_visibility<K, n>(a, b, occ)); }, budget / 4, row.builds);
  row.inner = s->stats.inner_nodes;
  row.leaves = s->stats.leaves;
  row.culled = s->stats.culled_empty + s->stats.culled_shaft;
  std::string verdict;
  std::size_t runs = 0;
  try {
    row.decision =
        cpu_per_call([&] { verdict = std::string(to_string(visibility(*s).visibility)); }, budget / 4, runs);
  } catch (const Error& e) {
    verdict = "error " + std::string(e.rule());
  }
  std::snprintf(row.verdict, sizeof row.verdict, "%s", verdict.c_str());
  const RegionQuery<K, n> q(*s);
  const auto pts = points_on_b<n>(32);
  std::size_t i = 0;
  row.region = cpu_per_call([&] { benchmark::DoNotOptimize(q.query(pts[i++ % pts.size()]).fraction); },
                            budget / 4, runs);
  return row;
}

template <class K, std::size_t n>
void sweep_family(bool clustered, std::size_t cap, double budget) {
  const char* dist = clustered ? "clustered" : "random";
  bool stopped = false;
  for (std::size_t m : {1, 2, 5, 10, 20, 50, 100, 200}) {
    if (m > cap) break;
    std::printf("| %zu | %s | %s | %zu |", n, dist, K::name, m);
    if (stopped) {
      std::printf(" not run (a smaller count exceeded) | | | | | | |\n");
      continue;
    }
    std::string why;
    const auto row = in_child<SweepRow>([&] { return sweep_one<K, n>(m, clustered, budget); }, budget, why);
    if (!row) {
      std::printf(" %s | | | | | | |\n", why.c_str());
      stopped = true;
      continue;
    }
    std::printf(" %s (%zu) | %zu | %zu | %s | %s | %s | %s |\n", time_text(row->build).c_str(), row->builds,
                row->inner, row->culled, time_text(row->decision).c_str(),
                time_text(row->build + row->decision).c_str(), row->verdict, time_text(row->region).c_str());
  }
  std::fflush(stdout);
}

template <std::size_t n>
void sweep_dimension(std::size_t cap, double budget) {
  for (bool clustered : {false, true}) {
    sweep_family<Double, n>(clustered, cap, budget);
    sweep_family<Filtered, n>(clustered, cap, budget);
    sweep_family<Exact, n>(clustered, cap, budget);
  }
}

void sweep(std::size_t cap, double budget, const std::string& dims) {
  std::printf("\nsweep: CPU time per configuration capped at %s\n", time_text(budget).c_str());
  std::printf(
      "| n | scene | kernel | occluders | build (CPU per call (calls)) | inner nodes | culled | decision |"
      " `visible` = build + decision | verdict | `visible_region` per point |\n");
  std::printf("| ---: | --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | --- | ---: |\n");
  if (dims.find('2') != std::string::npos) sweep_dimension<2>(cap, budget);
  if (dims.find('3') != std::string::npos) sweep_dimension<3>(cap, budget);
  if (dims.find('4') != std::string::npos) sweep_dimension<4>(cap, budget);
  if (dims.find('5') != std::string::npos) sweep_dimension<5>(cap, budget);
}

// The lazy `visible` query (sampled.hpp) against the full build, on the
// same scenes: `seeds` scenes per row, each query timed by cpu_per_call,
// medians over the scenes. The two run in separate children, so a full
// build over the budget still leaves the lazy figures.
struct LazyRow {
  double seconds = 0;            // median CPU time per query
  std::size_t answered = 0;      // scenes the pre-pass answered (lazy child)
  std::size_t verdicts[3] = {};  // none / partial / full
  char verdict[64] = {};
};

template <class K, std::size_t n>
LazyRow lazy_one(std::size_t m, bool clustered, std::size_t seeds, bool lazy, double budget) {
  LazyRow row;
  std::vector<double> times;
  const auto a = end_face<n>(0), b = end_face<n>(1);
  for (std::size_t seed = 1; seed <= seeds; ++seed) {
    const auto occ = occluders<n>(m, clustered, seed);
    VisibilityAnswer<n> r;
    std::size_t runs = 0;
    const auto query = [&] {
      r = lazy ? visibility<K, n>(a, b, occ) : visibility(build_visibility<K, n>(a, b, occ));
    };
    times.push_back(cpu_per_call(query, budget / 4 / static_cast<double>(seeds), runs));
    ++row.verdicts[static_cast<int>(r.visibility)];
    if (lazy) {  // without a tree: partial by two lines, or full (blocked.hpp)
      auto s = visibility_input<K, n>(a, b, occ);
      const auto w = sampled_witnesses<K, n>(s, admitted_per_piece<K, n>(s, s.stats));
      row.answered += w.partial() || (w.visible && !occluded_has_measure<K, n>(s)) ? 1 : 0;
    }
  }
  row.seconds = median(times);
  return row;
}

std::string ratio_text(double r) {
  char buf[32];
  std::snprintf(buf, sizeof buf, r >= 10 ? "%.0fx" : "%.1fx", r);
  return buf;
}

std::string verdict_text(const LazyRow& r) {
  return std::to_string(r.verdicts[0]) + "/" + std::to_string(r.verdicts[1]) + "/" +
         std::to_string(r.verdicts[2]);
}

template <class K, std::size_t n>
void lazy_family(bool clustered, std::size_t cap, double budget, std::size_t seeds) {
  const char* dist = clustered ? "clustered" : "random";
  for (std::size_t m : {1, 2, 5, 10, 20, 50}) {
    if (m > cap) break;
    std::string why_lazy, why_full;
    const auto lazy = in_child<LazyRow>([&] { return lazy_one<K, n>(m, clustered, seeds, true, budget); },
                                        budget, why_lazy);
    const auto full = in_child<LazyRow>([&] { return lazy_one<K, n>(m, clustered, seeds, false, budget); },
                                        budget, why_full);
    // A child that caught an exception reports it in `verdict`, not as a
    // row of zero counts.
    if (lazy && lazy->verdict[0]) why_lazy = lazy->verdict;
    if (full && full->verdict[0]) why_full = full->verdict;
    const auto ok = [](const std::optional<LazyRow>& r) { return r && !r->verdict[0]; };
    std::printf(
        "| %zu | %s | %s | %zu | %s | %s | %s | %s | %s |\n", n, dist, K::name, m,
        ok(lazy) ? (std::to_string(lazy->answered) + " of " + std::to_string(seeds)).c_str() : "",
        ok(lazy) ? time_text(lazy->seconds).c_str() : why_lazy.c_str(),
        ok(full) ? time_text(full->seconds).c_str() : why_full.c_str(),
        ok(lazy) && ok(full) ? ratio_text(full->seconds / lazy->seconds).c_str() : "",
        ok(full) ? verdict_text(*full).c_str() : (ok(lazy) ? verdict_text(*lazy) + " (lazy)" : "").c_str());
    std::fflush(stdout);
  }
}

// `dims`: the digits of the dimensions to run (NVIS_VIS_BENCH_LAZY_DIMS,
// default "3"); Exact only at n = 3, where it is the certified baseline.
void lazy_table(std::size_t cap, double budget, std::size_t seeds, const std::string& dims) {
  std::printf(
      "\nlazy: the sampled pre-pass against the full build, n in {%s}, %zu scenes per row, medians;"
      " CPU time per row and path capped at %s\n",
      dims.c_str(), seeds, time_text(budget).c_str());
  std::printf(
      "| n | scene | kernel | occluders | pre-pass answered | lazy `visible` | full `visible` | speed-up |"
      " verdicts none/partial/full |\n");
  std::printf("| ---: | --- | --- | ---: | ---: | ---: | ---: | ---: | --- |\n");
  for (const char d : dims)
    for (bool clustered : {false, true}) {
      if (d == '2') lazy_family<Filtered, 2>(clustered, cap, budget, seeds);
      if (d == '3') lazy_family<Filtered, 3>(clustered, cap, budget, seeds);
      if (d == '3') lazy_family<Exact, 3>(clustered, cap, budget, seeds);
      if (d == '4') lazy_family<Filtered, 4>(clustered, cap, budget, seeds);
      if (d == '5') lazy_family<Filtered, 5>(clustered, cap, budget, seeds);
    }
}

template <class K, std::size_t n>
void register_all(std::int64_t max_occ) {
  const std::string k = K::name;
  for (bool clustered : {false, true}) {
    const std::string dist = clustered ? "clustered" : "random";
    const std::string tail = "/n=" + std::to_string(n) + "/" + dist + "/" + k;
    auto* v = benchmark::RegisterBenchmark(
        ("visible" + tail).c_str(), [clustered](benchmark::State& s) { bm_visible<K, n>(s, clustered); });
    auto* f = benchmark::RegisterBenchmark(("visible_full" + tail).c_str(), [clustered](benchmark::State& s) {
      bm_visible_full<K, n>(s, clustered);
    });
    auto* r = benchmark::RegisterBenchmark(
        ("region" + tail).c_str(), [clustered](benchmark::State& s) { bm_region<K, n>(s, clustered); });
    for (std::int64_t m : {1, 2, 5, 10})
      if (m <= max_occ) {
        v->Arg(m);
        f->Arg(m);
        r->Arg(m);
      }
    v->Unit(benchmark::kMillisecond);
    f->Unit(benchmark::kMillisecond);
    r->Unit(benchmark::kMicrosecond);
  }
}

}  // namespace

int main(int argc, char** argv) {
  const auto cap = static_cast<std::size_t>(gen::env_u64("NVIS_VIS_BENCH_MAX", 200));
  const double budget = static_cast<double>(gen::env_u64("NVIS_VIS_BENCH_BUDGET", 20));
  const char* dims = std::getenv("NVIS_VIS_BENCH_DIMS");
  if (gen::env_u64("NVIS_VIS_BENCH_OPTIONS", 1) != 0) {
    // Without skip_uncut every visible leaf gets every hyperplane, so the
    // plain tree grows multiplicatively: small scenes only.
    option_table<2>(std::min<std::size_t>(cap, 6));
    option_table<3>(std::min<std::size_t>(cap, 6));
    option_table<4>(std::min<std::size_t>(cap, 3));
  }
  if (gen::env_u64("NVIS_VIS_BENCH_LAZY", 1) != 0)
    lazy_table(std::min<std::size_t>(cap, 50), budget, gen::env_u64("NVIS_VIS_BENCH_SEEDS", 10),
               std::getenv("NVIS_VIS_BENCH_LAZY_DIMS") ? std::getenv("NVIS_VIS_BENCH_LAZY_DIMS") : "3");
  if (gen::env_u64("NVIS_VIS_BENCH_SWEEP", 1) != 0) sweep(cap, budget, dims && *dims ? dims : "2345");
  std::fflush(stdout);
  const auto small = static_cast<std::int64_t>(std::min<std::size_t>(cap, 10));
  register_all<Filtered, 3>(small);
  register_all<Double, 3>(small);
  register_all<Exact, 3>(small);
  register_all<Filtered, 2>(small);
  register_all<Filtered, 4>(std::min<std::int64_t>(small, 5));
  register_all<Filtered, 5>(std::min<std::int64_t>(small, 2));
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
}
