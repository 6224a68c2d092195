// Polytopes of the line space, n = 2..5, every kernel: the time to build the
// minimal polytope of two faces, and the time per split along chains of
// random splits that really cut (stability/polytope_inputs.hpp), with PPL
// and cddlib splitting the same polytopes in the same run as anchors.
// PPL's and cdd's untimed set-up (copies, matrices) is excluded with
// PauseTiming. Counters: the polytope's vertices, facets and edges (build),
// the mean vertices and facets of the polytopes split (split), and
// "invalid", the fraction of the kernel's own splits with a part the
// validator rejects (stab::valid_parts: for a floating kernel, all but the
// exact-zero incidence check, which a rounded vertex always fails). "split_nonminimal" rows split the
// non-minimal polytope of earlier work (nonminimal_polytope.hpp) of the same faces along the same chain.
//
// Sizes from the environment: NVIS_CHAIN (splits per chain, default 20),
// NVIS_MAX_N (largest dimension, default 5), NVIS_CDD_MAX_N (largest
// dimension given to cddlib, default 3: it does not finish from n = 4 on),
// NVIS_RANDOM5 (1 to include two random 4-simplices, about 16,000 facets),
// NVIS_NONMINIMAL (0 to leave out the non-minimal rows).
//
// bench-link: ppl gmpxx gmp cddgmp
#include <benchmark/benchmark.h>

#include <cstdio>
#include <map>
#include <optional>
#include <string>
#include <utility>

#include "common/flags.hpp"
#include "nvis/kernels/kernels.hpp"
#include "nvis/kernels/mpfr.hpp"
#include "nvis/testing/nonminimal_polytope.hpp"
#include "stability/chains.hpp"
#include "stability/cpu_table.hpp"
#include "stability/polytope_inputs.hpp"
#include "stability/ppl_cdd.hpp"

namespace {

using namespace nvis;
using bench::Shape;

std::size_t chain_length() {
  return gen::env_u64("NVIS_CHAIN", 20);
}

// The inputs of one (n, shape): the faces and the recorded chain, made once.
template <std::size_t n>
struct Inputs {
  bench::FacePoints<n> faces;
  bench::ChainSpec<n> chain;
};

template <std::size_t n>
const Inputs<n>& inputs(Shape s) {
  static std::map<Shape, Inputs<n>> cache;
  auto it = cache.find(s);
  if (it == cache.end()) {
    Inputs<n> in{bench::face_pair<n>(s, 11 + n), {}};
    in.chain = bench::make_chain<n>(bench::minimal_cone<Filtered, n>(in.faces), chain_length(), 101 + n);
    it = cache.emplace(s, std::move(in)).first;
  }
  return it->second;
}

// A floating kernel may reject valid faces (Double does on two octagons:
// its double description loses a dimension); that is reported, not timed.
template <class K, std::size_t n>
void bm_build(benchmark::State& state, Shape s) {
  const auto& f = inputs<n>(s).faces;
  const Face<n> a = make_face<K, n>(f.a), b = make_face<K, n>(f.b);
  try {
    minimal_polytope<K, n>(a, b);
  } catch (const Error& err) {
    return state.SkipWithError(err.what());
  }
  std::size_t v = 0, fc = 0, e = 0;
  for (auto _ : state) {
    const auto mp = minimal_polytope<K, n>(a, b);
    const auto& c = mp.pairs.front().front();
    v = c.num_vertices(), fc = c.num_facets(), e = c.edges().size();
    benchmark::DoNotOptimize(c);
  }
  state.counters["vertices"] = static_cast<double>(v);
  state.counters["facets"] = static_cast<double>(fc);
  state.counters["edges"] = static_cast<double>(e);
}

// The cones of a kernel's replay of the chain: cones[i] is split by hs[i];
// invalid: how many of those splits gave a part the validator rejects.
template <class K, std::size_t n>
struct Replay {
  std::vector<LineCone<K, n>> cones;
  std::vector<LineVec<K, n>> hs;
  std::size_t invalid = 0;
};

// The polytope a chain starts from: the minimal one, or the non-minimal one
// of earlier work for the same faces (it contains the minimal one, so the
// chain's hyperplanes, through interior points of the minimal polytope, cut
// it too).
template <class K, std::size_t n>
LineCone<K, n> start_cone(const bench::FacePoints<n>& f, bool minimal) {
  if (minimal) return bench::minimal_cone<K, n>(f);
  return nonminimal_polytope<K, n>(make_face<K, n>(f.a), make_face<K, n>(f.b)).front();
}

template <class K, std::size_t n>
Replay<K, n> replay(Shape s, bool minimal = true) {
  const auto& in = inputs<n>(s);
  Replay<K, n> r;
  std::optional<LineCone<K, n>> cur = start_cone<K, n>(in.faces, minimal);
  for (const auto& step : in.chain) {
    r.cones.push_back(*cur);
    r.hs.push_back(flat_vec<K, n>(step.flat, 1));
    auto parts = split(*cur, r.hs.back());
    r.invalid += stab::valid_parts(parts) ? 0 : 1;
    cur = bench::follow(std::move(parts), step.side);
    if (!cur) break;
  }
  return r;
}

template <class Cones>
void size_counters(benchmark::State& state, const Cones& cones) {
  double v = 0, f = 0;
  for (const auto& c : cones)
    v += static_cast<double>(c.num_vertices()), f += static_cast<double>(c.num_facets());
  const double m = cones.empty() ? 1 : static_cast<double>(cones.size());
  state.counters["vertices"] = v / m;
  state.counters["facets"] = f / m;
  state.counters["splits"] = static_cast<double>(cones.size());
}

template <class K, std::size_t n>
void replay_counters(benchmark::State& state, const Replay<K, n>& r) {
  size_counters(state, r.cones);
  state.counters["invalid"] =
      r.cones.empty() ? 0 : static_cast<double>(r.invalid) / static_cast<double>(r.cones.size());
}

// One split per iteration, walking the chain from its start: the polytope
// split at step i is the part this kernel itself produced at step i-1.
template <class K, std::size_t n>
void bm_split(benchmark::State& state, Shape s, bool minimal) {
  Replay<K, n> r;
  try {
    r = replay<K, n>(s, minimal);
  } catch (const Error& err) {
    return state.SkipWithError(err.what());
  }
  const auto& chain = inputs<n>(s).chain;
  if (r.hs.empty()) return state.SkipWithError("empty chain");
  std::optional<LineCone<K, n>> held;
  const LineCone<K, n>* cur = &r.cones.front();
  std::size_t i = 0;
  for (auto _ : state) {
    auto next = bench::follow(split(*cur, r.hs[i]), chain[i].side);
    if (++i == r.hs.size() || !next) {
      i = 0;
      cur = &r.cones.front();
    } else {
      held = std::move(next);
      cur = &*held;
    }
  }
  replay_counters(state, r);
}

template <std::size_t n>
void bm_split_ppl(benchmark::State& state, Shape s) {
  constexpr std::size_t D = line_space_dim<n>;
  const auto r = replay<Exact, n>(s);
  std::vector<bench::PPL::C_Polyhedron> base;
  std::vector<bench::PPL::Linear_Expression> hs;
  for (std::size_t i = 0; i < r.cones.size(); ++i) {
    base.push_back(bench::ppl_cone<D>(r.cones[i]));
    hs.push_back(bench::ppl_expr<D>(r.hs[i]));
  }
  std::size_t i = 0;
  for (auto _ : state) {
    state.PauseTiming();
    bench::PPL::C_Polyhedron pos = base[i], neg = base[i];
    state.ResumeTiming();
    bench::ppl_cut(pos, hs[i], 1);
    bench::ppl_cut(neg, hs[i], -1);
    i = (i + 1) % base.size();
  }
  size_counters(state, r.cones);
}

template <std::size_t n>
void bm_split_cdd(benchmark::State& state, Shape s) {
  constexpr std::size_t D = line_space_dim<n>;
  const auto r = replay<Exact, n>(s);
  std::size_t i = 0;
  for (auto _ : state) {
    state.PauseTiming();
    dd_MatrixPtr pos = bench::cdd_matrix<D>(r.cones[i], r.hs[i], 1);
    dd_MatrixPtr neg = bench::cdd_matrix<D>(r.cones[i], r.hs[i], -1);
    state.ResumeTiming();
    const long a = bench::cdd_generators(pos), b = bench::cdd_generators(neg);
    state.PauseTiming();
    dd_FreeMatrix(pos);
    dd_FreeMatrix(neg);
    state.ResumeTiming();
    if (a < 0 || b < 0) return state.SkipWithError("cdd error");
    i = (i + 1) % r.cones.size();
  }
  size_counters(state, r.cones);
}

template <class K, std::size_t n>
void register_kernel(Shape s) {
  const std::string tail = "/n=" + std::to_string(n) + "/" + bench::to_string(s) + "/" + K::name;
  benchmark::RegisterBenchmark(("build" + tail).c_str(), bm_build<K, n>, s)->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark(("split" + tail).c_str(), bm_split<K, n>, s, true)
      ->Unit(benchmark::kMicrosecond);
  if (gen::env_u64("NVIS_NONMINIMAL", 1))
    benchmark::RegisterBenchmark(("split_nonminimal" + tail).c_str(), bm_split<K, n>, s, false)
        ->Unit(benchmark::kMicrosecond);
}

template <std::size_t n>
void register_shape(Shape s) {
  register_kernel<Double, n>(s);
  register_kernel<Filtered, n>(s);
  register_kernel<Exact, n>(s);
  register_kernel<Mpfr<106>, n>(s);
  register_kernel<Mpfr<212>, n>(s);
  const std::string tail = "/n=" + std::to_string(n) + "/" + bench::to_string(s) + "/";
  benchmark::RegisterBenchmark(("split" + tail + "ppl").c_str(), bm_split_ppl<n>, s)
      ->Unit(benchmark::kMicrosecond);
  if (n <= gen::env_u64("NVIS_CDD_MAX_N", 3))
    benchmark::RegisterBenchmark(("split" + tail + "cdd").c_str(), bm_split_cdd<n>, s)
        ->Unit(benchmark::kMicrosecond);
}

template <std::size_t n>
void register_dimension() {
  if (n > gen::env_u64("NVIS_MAX_N", 5)) return;
  register_shape<n>(Shape::Standard);
  if (n < 5 || gen::env_u64("NVIS_RANDOM5", 0)) register_shape<n>(Shape::Random);
  if constexpr (n == 3) {
    register_shape<n>(Shape::Quad);
    register_shape<n>(Shape::Octagon);
  }
}

}  // namespace

int main(int argc, char** argv) {
  const std::string csv = nvis::bench::take_extra_flags(argc, argv).ratio_csv;
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  register_dimension<2>();
  register_dimension<3>();
  register_dimension<4>();
  register_dimension<5>();
  nvis::bench::CpuTable reporter({"double", "filtered", "exact", "mpfr106", "mpfr212", "ppl", "cdd"},
                                 "double", "filtered", {"ppl", "cdd"}, csv);
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  return 0;
}
