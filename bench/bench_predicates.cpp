// The input predicates per kernel and dimension: side (the (n+1)x(n+1)
// orientation determinant) and stabs (Theorem 3 on a simplex face), on
// random, exactly degenerate and near-degenerate inputs; ns per call, ratios
// to Double in the same run, and CGAL's Epick_d orientation of the same
// points as the anchor. Before timing, it counts how often the floating
// kernels' signs differ from Exact's and how often each stage of Filtered
// decided.
#include <benchmark/benchmark.h>
#include <gmpxx.h>
#include <unistd.h>

#include <boost/multiprecision/cpp_int.hpp>
#include <cstdio>
#include <string>
#include <utility>

#include "common/cases.hpp"
#include "common/flags.hpp"
#include "common/ratio_reporter.hpp"
#include "nvis/geometry/stabs.hpp"
#include "nvis/kernels/kernels.hpp"
#include "nvis/kernels/mpfr.hpp"

#ifdef NVIS_HAVE_EIGEN3
#include <CGAL/Epick_d.h>
#endif

namespace {

using namespace nvis;
using gen::InputClass;
using nvis::bench::num_cases;

constexpr std::array<InputClass, 3> timed_classes{InputClass::Random, InputClass::Degenerate,
                                                  InputClass::NearDegenerate};

template <class K, std::size_t n>
void bm_side(benchmark::State& state, InputClass c) {
  const auto& cases = bench::side_cases<n>(c);
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& s = cases[i];
    benchmark::DoNotOptimize(side<K, n>(s.p, s.q, s.flat));
    i = (i + 1) & (num_cases - 1);
  }
}

template <class K, std::size_t n>
void bm_stabs(benchmark::State& state, InputClass c) {
  const auto& cases = bench::stab_cases<K, n>(c);
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& s = cases[i];
    benchmark::DoNotOptimize(stabs<K, n>(s.p, s.q, s.face));
    i = (i + 1) & (num_cases - 1);
  }
}

#ifdef NVIS_HAVE_EIGEN3
// Orientation of n+1 affine points of R^n: the same determinant as side's.
template <std::size_t n>
void bm_side_epick(benchmark::State& state, InputClass c) {
  using EK = CGAL::Epick_d<CGAL::Dimension_tag<static_cast<int>(n)>>;
  using P = typename EK::Point_d;
  std::vector<std::array<P, n + 1>> cases;
  for (const auto& pts : bench::point_cases<n>(c)) {
    std::array<P, n + 1> a;
    for (std::size_t j = 0; j <= n; ++j) a[j] = P(pts[j].begin(), pts[j].end());
    cases.push_back(a);
  }
  const auto orient = EK().orientation_d_object();
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(orient(cases[i].begin(), cases[i].end()));
    i = (i + 1) & (num_cases - 1);
  }
}
#endif

// The exact number types on the same polynomial (the unrolled determinant
// of differences), on the integer-grid degenerate rows, where an exact
// evaluation is what a filtered kernel ends up paying; cpp_int and mpz
// need integer inputs, which these are.
template <class T, std::size_t n>
void bm_det_type(benchmark::State& state) {
  const auto& cases = bench::side_cases<n>(InputClass::Degenerate);
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& s = cases[i];
    std::array<HPoint<n>, n + 1> rows;
    rows[0] = s.p;
    rows[1] = s.q;
    for (std::size_t j = 0; j + 1 < n; ++j) rows[j + 2] = s.flat.points[j];
    benchmark::DoNotOptimize(determinant<T, n + 1>(rows));
    i = (i + 1) & (num_cases - 1);
  }
}

template <std::size_t n>
void register_det_types() {
  namespace mp = boost::multiprecision;
  const std::string g = "det_type/n=" + std::to_string(n) + "/degenerate/";
  benchmark::RegisterBenchmark((g + "double").c_str(), bm_det_type<double, n>)->Unit(benchmark::kNanosecond);
  benchmark::RegisterBenchmark((g + "mpzf").c_str(), bm_det_type<CGAL::Mpzf, n>)
      ->Unit(benchmark::kNanosecond);
  benchmark::RegisterBenchmark((g + "mpz").c_str(), bm_det_type<mpz_class, n>)->Unit(benchmark::kNanosecond);
  benchmark::RegisterBenchmark((g + "mpq").c_str(), bm_det_type<mpq_class, n>)->Unit(benchmark::kNanosecond);
  benchmark::RegisterBenchmark((g + "cpp_int").c_str(), bm_det_type<mp::cpp_int, n>)
      ->Unit(benchmark::kNanosecond);
  benchmark::RegisterBenchmark((g + "cpp_rational").c_str(), bm_det_type<mp::cpp_rational, n>)
      ->Unit(benchmark::kNanosecond);
  benchmark::RegisterBenchmark((g + "residues4").c_str(), bm_det_type<Residues<4>, n>)
      ->Unit(benchmark::kNanosecond);
}

template <class K, std::size_t n>
std::size_t side_disagreements(InputClass c) {
  std::size_t wrong = 0;
  for (const auto& s : bench::side_cases<n>(c))
    wrong += side<K, n>(s.p, s.q, s.flat) != side<Exact, n>(s.p, s.q, s.flat);
  return wrong;
}

template <std::size_t n>
void report_signs(InputClass c) {
  filter_stats() = {};
  for (const auto& s : bench::side_cases<n>(c)) benchmark::DoNotOptimize(side<Filtered, n>(s.p, s.q, s.flat));
  const FilterStats f = filter_stats();
  // What orientation's column filter settled never reaches Filtered::sign.
  const unsigned long long column =
      num_cases - (f.static_hits + f.modular_hits + f.interval_hits + f.exact_calls);
  std::size_t stab_wrong = 0;
  const auto& de = bench::stab_cases<Double, n>(c);
  const auto& ex = bench::stab_cases<Exact, n>(c);
  for (std::size_t i = 0; i < de.size(); ++i)
    stab_wrong +=
        stabs<Double, n>(de[i].p, de[i].q, de[i].face) != stabs<Exact, n>(ex[i].p, ex[i].q, ex[i].face);
  std::printf(
      "n=%zu %-10s side wrong: double %4zu  mpfr106 %4zu  mpfr212 %4zu   stabs wrong: double %4zu   "
      "filtered stages: column %4llu static %4llu modular %4llu interval %4llu exact %4llu   (of %zu)\n",
      n, std::string(to_string(c)).c_str(), side_disagreements<Double, n>(c),
      side_disagreements<Mpfr<106>, n>(c), side_disagreements<Mpfr<212>, n>(c), stab_wrong, column,
      f.static_hits, f.modular_hits, f.interval_hits, f.exact_calls, num_cases);
}

template <class K, std::size_t n>
void register_kernel(InputClass c) {
  const std::string tail = "/n=" + std::to_string(n) + "/" + std::string(to_string(c)) + "/" + K::name;
  benchmark::RegisterBenchmark(("side" + tail).c_str(), bm_side<K, n>, c)->Unit(benchmark::kNanosecond);
  benchmark::RegisterBenchmark(("stabs" + tail).c_str(), bm_stabs<K, n>, c)->Unit(benchmark::kNanosecond);
}

template <std::size_t n>
void register_dimension() {
  for (InputClass c : timed_classes) {
    register_kernel<Double, n>(c);
    register_kernel<Filtered, n>(c);
    register_kernel<Exact, n>(c);
    register_kernel<Mpfr<106>, n>(c);
    register_kernel<Mpfr<212>, n>(c);
#ifdef NVIS_HAVE_EIGEN3
    const std::string name = "side/n=" + std::to_string(n) + "/" + std::string(to_string(c)) + "/epick_d";
    benchmark::RegisterBenchmark(name.c_str(), bm_side_epick<n>, c)->Unit(benchmark::kNanosecond);
#endif
  }
}

template <std::size_t... n>
void for_dimensions(std::index_sequence<n...>) {
  std::printf("sign disagreements with Exact on %zu cases per class (counted, not asserted)\n", num_cases);
  for (InputClass c : gen::all_classes) (report_signs<n + 2>(c), ...);
  (register_dimension<n + 2>(), ...);
  (register_det_types<n + 2>(), ...);
}

}  // namespace

int main(int argc, char** argv) {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  const std::string csv = nvis::bench::take_extra_flags(argc, argv).ratio_csv;
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  for_dimensions(std::make_index_sequence<4>{});
  const auto colour = isatty(fileno(stdout)) ? benchmark::ConsoleReporter::OO_Defaults
                                             : benchmark::ConsoleReporter::OO_Tabular;
  nvis::bench::RatioReporter reporter(colour,
                                      {"double", "filtered", "exact", "mpfr106", "mpfr212", "epick_d", "mpzf",
                                       "mpz", "mpq", "cpp_int", "cpp_rational", "residues4"},
                                      "double", "filtered", "epick_d", csv);
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  return 0;
}
