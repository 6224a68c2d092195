// The tail cost of the `visible` query from scratch at scene sizes: the
// fuzz harness's scene generator (fuzz/nvis_fuzz/gen_scenes.hpp: random,
// integer-grid and dyadic frames, one scene in four at extreme magnitudes;
// faces sharing points, touching or cutting each other's hyperplane;
// occluders random, between, touching, coplanar, sharing, overlapping)
// with a fixed number of valid occluders, each query under a CPU-time limit
// (budget.hpp), as `nvis query` runs it with "limit". Prints the median,
// p90, p99 and largest CPU time per query and the outcomes: none, partial,
// full, refused (a face or pair rule), limit.exceeded.
//
//   bench_query_p99 [--dim 4|5] [--occluders K] [--scenes N] [--limit S] [--kernel filtered|exact] [--seed X]
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <ctime>
#include <map>
#include <string>
#include <vector>

#include "nvis/kernels/budget.hpp"
#include "nvis/kernels/kernels.hpp"
#include "nvis/visibility/visibility.hpp"
#include "nvis_fuzz/gen_scenes.hpp"

namespace {

struct Options {
  std::size_t dim = 4, occluders = 50, scenes = 100;
  double limit = 1;
  std::string kernel = "filtered";
  std::uint64_t seed = 1;
};

double cpu_now() {
  timespec t;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

// 0 none, 1 partial, 2 full, 3 refused (its rule counted), 4 limit.exceeded.
template <class K, std::size_t n>
int answer(const nvis::fuzz::SceneInput<n>& in, const std::vector<std::vector<nvis::Point<n>>>& occ,
           double limit, std::map<std::string, int>& rules) {
  nvis::Budget budget;
  budget.limit_cpu_seconds(limit);
  try {
    nvis::BudgetScope scope(budget);
    return static_cast<int>(nvis::visibility<K, n>(in.a.pts, in.b.pts, occ).visibility);
  } catch (const nvis::Error& e) {
    if (e.rule() == "limit.exceeded") return 4;
    ++rules[e.rule()];
    return 3;
  }
}

template <class K, std::size_t n>
void run(const Options& o) {
  std::vector<double> t;
  int outcomes[5] = {0, 0, 0, 0, 0};
  std::map<std::string, int> rules;
  // Draws are bounded, so a generator that yields no valid faces ends the
  // run with fewer scenes instead of looping.
  for (std::uint64_t i = 0; t.size() < o.scenes && i < 100 * o.scenes; ++i) {
    nvis::fuzz::Source src(o.seed * 1000003u + i);
    const auto pool = nvis::fuzz::random_pool<n>(src);
    auto in = nvis::fuzz::random_scene<n>(src, pool, 3 * o.occluders);
    // A query whose A or B is no face is refused at once: not a scene size.
    if (!nvis::fuzz::valid_face<n>(in.a) || !nvis::fuzz::valid_face<n>(in.b)) continue;
    // Scene sizes: K occluders that are valid faces (one invalid face
    // makes the whole query an error), the first K of 3K drawn.
    std::erase_if(in.occluders, [](const auto& f) { return !nvis::fuzz::valid_face<n>(f); });
    if (in.occluders.size() > o.occluders) in.occluders.resize(o.occluders);
    std::vector<std::vector<nvis::Point<n>>> occ;
    for (const auto& f : in.occluders) occ.push_back(f.pts);
    const double start = cpu_now();
    ++outcomes[answer<K, n>(in, occ, o.limit, rules)];
    t.push_back(cpu_now() - start);
  }
  if (t.empty()) {
    std::fprintf(stderr, "bench_query_p99: no scene with valid faces A and B in %zu draws\n", 100 * o.scenes);
    return;
  }
  std::sort(t.begin(), t.end());
  const auto at = [&](double q) { return t[std::min(t.size() - 1, std::size_t(q * double(t.size())))]; };
  std::string refused;
  for (const auto& [rule, count] : rules)
    refused += (refused.empty() ? "" : ", ") + rule + " " + std::to_string(count);
  std::printf("| %zu | %zu | %s | %zu | %.3f | %.3f | %.3f | %.3f | %d/%d/%d/%d/%d | %s |\n", n, o.occluders,
              K::name, t.size(), at(0.5), at(0.9), at(0.99), t.back(), outcomes[0], outcomes[1], outcomes[2],
              outcomes[3], outcomes[4], refused.c_str());
}

template <std::size_t n>
void run_kernel(const Options& o) {
  if (o.kernel == "exact")
    run<nvis::Exact, n>(o);
  else
    run<nvis::Filtered, n>(o);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Median and tail CPU time of visible queries on the fuzz generator's scenes"};
  Options o;
  app.add_option("--dim", o.dim, "n")->check(CLI::IsMember({2, 3, 4, 5}));
  app.add_option("--occluders", o.occluders, "occluders per scene");
  app.add_option("--scenes", o.scenes, "scenes")->check(CLI::PositiveNumber);
  app.add_option("--limit", o.limit, "CPU seconds per query")->check(CLI::PositiveNumber);
  app.add_option("--kernel", o.kernel, "filtered or exact")->check(CLI::IsMember({"filtered", "exact"}));
  app.add_option("--seed", o.seed, "scene seed");
  CLI11_PARSE(app, argc, argv);
  if (o.dim == 2) run_kernel<2>(o);
  if (o.dim == 3) run_kernel<3>(o);
  if (o.dim == 4) run_kernel<4>(o);
  if (o.dim == 5) run_kernel<5>(o);
}
