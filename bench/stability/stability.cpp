// The stability sweep: for each kernel (Double,
// Mpfr<106>, Mpfr<212>, Filtered, Exact), each n = 2..5 and each degeneracy
// scale 2^-k, the rate of wrong answers against Exact and the time per
// operation, for: side signs, stabs, the minimal-polytope classification
// (classify, the step of minimal_polytope that decides it), and split
// chains of 10 and 30 splits by hyperplanes within about 2^-k of a vertex
// (a chain fails when any intermediate polytope is invalid or an error is
// thrown; the first 10 splits of each 30-chain are the 10-chain).
//
// Settings from the environment: NVIS_STAB_SCALES (comma-separated k,
// default 1,4,8,...,60), NVIS_STAB_CASES (cases per scale and test, default
// 200), NVIS_STAB_CHAINS (chains per scale, default 2), NVIS_MAX_N (default
// 5), NVIS_SEED (default 1).
//
// CSV (to the file given as the first argument, or stdout):
//   n,kernel,log2_scale,test,cases,failures,mismatches,ns_per_op,mean_vertices,stopped
// (for chains: ns_per_op is the time per split, mean_vertices the mean
// vertex count of the polytopes split, stopped the chains of a floating
// kernel stopped because its polytope outgrew Exact's (chains.hpp), which
// count as mismatches; tests chainL start from the minimal polytope, nonminL
// from the non-minimal one, on the same L splits).
#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include "nvis/geometry/stabs.hpp"
#include "nvis/kernels/mpfr.hpp"
#include "stability/cases.hpp"
#include "stability/chains.hpp"

namespace {

using namespace nvis;
using Clock = std::chrono::steady_clock;

struct Row {
  std::size_t n;
  std::string kernel;
  int k;
  std::string test;
  std::size_t cases = 0, failures = 0, mismatches = 0, stopped = 0;
  double ns_per_op = 0, mean_vertices = 0;
};

std::ostream* out_csv = &std::cout;

void emit(const Row& r) {
  *out_csv << r.n << "," << r.kernel << "," << r.k << "," << r.test << "," << r.cases << "," << r.failures
           << "," << r.mismatches << "," << r.ns_per_op << "," << r.mean_vertices << "," << r.stopped << "\n";
  out_csv->flush();
}

double ns_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::nano>(Clock::now() - t0).count();
}

// Answers of one kernel on all cases, timed; an exception is an answer
// that differs from every real one.
template <class Answer, class Cases, class F>
Row timed_answers(const Cases& cases, const std::vector<Answer>& ref, F&& answer) {
  Row r;
  r.cases = cases.size();
  std::vector<std::optional<Answer>> got(cases.size());
  const auto t0 = Clock::now();
  for (std::size_t i = 0; i < cases.size(); ++i) {
    try {
      got[i] = answer(cases[i]);
    } catch (const std::exception&) {
    }
  }
  r.ns_per_op = ns_since(t0) / static_cast<double>(cases.size());
  for (std::size_t i = 0; i < cases.size(); ++i) r.failures += !got[i] || *got[i] != ref[i];
  r.mismatches = r.failures;
  return r;
}

template <std::size_t n>
struct Scale {
  int k;
  std::vector<stab::SideCase<n>> side;
  std::vector<stab::StabsCase<n>> stabs;
  std::vector<stab::ClassifyCase<n>> classify;
  std::vector<Sign> side_ref;
  std::vector<Stab> stabs_ref;
  std::vector<Configuration> classify_ref;
};

template <class K, std::size_t n>
Stab stabs_answer(const stab::StabsCase<n>& c) {
  return stabs<K, n>(c.p, c.q, make_face<K, n>(c.face));
}

template <class K, std::size_t n>
Configuration classify_answer(const stab::ClassifyCase<n>& c) {
  return classify<K, n>(make_face<K, n>(c.a), make_face<K, n>(c.b)).configuration;
}

template <std::size_t n>
Scale<n> make_scale(int k, std::size_t count) {
  gen::Rng rng(gen::env_u64("NVIS_SEED", 1) * 7919 + n * 131 + static_cast<std::uint64_t>(k));
  const double eps = std::ldexp(1.0, -k);
  Scale<n> s{k, {}, {}, {}, {}, {}, {}};
  for (std::size_t i = 0; i < count; ++i) {
    s.side.push_back(stab::side_case<n>(rng, eps));
    s.stabs.push_back(stab::stabs_case<n>(rng, eps));
    s.classify.push_back(stab::classify_case<n>(rng, eps));
    const auto& r = s.side.back().rows;
    s.side_ref.push_back(orientation<Exact, n + 1>(r));
    s.stabs_ref.push_back(stabs_answer<Exact, n>(s.stabs.back()));
    s.classify_ref.push_back(classify_answer<Exact, n>(s.classify.back()));
  }
  return s;
}

// side and stabs time the predicate on prebuilt inputs; stabs and classify
// include building the faces with the kernel, as an application would.
template <class K, std::size_t n>
void predicate_rows(const Scale<n>& s) {
  Row r = timed_answers(s.side, s.side_ref, [](const auto& c) { return orientation<K, n + 1>(c.rows); });
  r.test = "side";
  r.n = n, r.kernel = K::name, r.k = s.k;
  emit(r);
  r = timed_answers(s.stabs, s.stabs_ref, [](const auto& c) { return stabs_answer<K, n>(c); });
  r.test = "stabs";
  r.n = n, r.kernel = K::name, r.k = s.k;
  emit(r);
  r = timed_answers(s.classify, s.classify_ref, [](const auto& c) { return classify_answer<K, n>(c); });
  r.test = "classify";
  r.n = n, r.kernel = K::name, r.k = s.k;
  emit(r);
}

template <std::size_t n>
struct ChainCase {
  bench::FacePoints<n> faces;
  bench::ChainSpec<n> spec, nonmin_spec;            // the splits, and as far as the non-minimal start runs
  std::vector<LineCone<Exact, n>> ref, nonmin_ref;  // Exact's replays from each start
};

// Two random simplices for n <= 4; the standard 4-simplices for n = 5 (two
// random ones have about 16,000 facets, too many for a sweep). The chain
// keeps the minimal start's parts under the vertex cap (strictly); from the
// non-minimal start it runs while Exact's parts stay under four times it.
template <std::size_t n>
std::vector<ChainCase<n>> make_chains(int k, std::size_t count) {
  std::vector<ChainCase<n>> out;
  const auto shape = n == 5 ? bench::Shape::Standard : bench::Shape::Random;
  for (std::size_t c = 0; c < count; ++c) {
    const std::uint64_t seed =
        gen::env_u64("NVIS_SEED", 1) * 104729 + n * 1009 + static_cast<std::uint64_t>(k) * 31 + c;
    ChainCase<n> cc{bench::face_pair<n>(shape, seed), {}, {}, {}, {}};
    cc.spec = bench::make_chain<n>(bench::minimal_cone<Filtered, n>(cc.faces), 30, seed, std::ldexp(1.0, -k),
                                   0, true);
    cc.ref = stab::exact_replay<n>(cc.faces, cc.spec);
    bool capped = false;
    cc.nonmin_ref =
        stab::exact_replay<n>(cc.faces, cc.spec, stab::Start::NonMinimal, 4 * bench::max_vertices(), &capped);
    cc.nonmin_spec = cc.spec;
    if (capped) cc.nonmin_spec.resize(cc.nonmin_ref.size() - 1);
    out.push_back(std::move(cc));
  }
  return out;
}

// Rows chain10/chain30 start from the minimal polytope, nonmin10/nonmin30
// from the non-minimal one, on the same splits.
template <class K, std::size_t n>
void chain_rows(const std::vector<ChainCase<n>>& chains, int k, stab::Start start) {
  std::vector<stab::ChainOutcome> outs;
  for (const auto& c : chains)
    outs.push_back(stab::replay_checked<K, n>(c.faces, start == stab::Start::Minimal ? c.spec : c.nonmin_spec,
                                              start == stab::Start::Minimal ? c.ref : c.nonmin_ref, start));
  const std::string name = start == stab::Start::Minimal ? "chain" : "nonmin";
  for (std::size_t len : {10u, 30u}) {
    Row r{n, K::name, k, name + std::to_string(len)};
    double ns = 0, splits = 0, vertices = 0;
    for (const auto& o : outs) {
      ++r.cases;
      r.failures += o.failed_at <= len;
      r.mismatches += o.mismatch_at <= len;
      r.stopped += o.stopped_at <= len;
      for (std::size_t i = 0; i < o.split_ns.size() && i < len; ++i)
        ns += o.split_ns[i], vertices += static_cast<double>(o.split_vertices[i]), ++splits;
    }
    r.ns_per_op = splits > 0 ? ns / splits : 0;
    r.mean_vertices = splits > 0 ? vertices / splits : 0;
    emit(r);
  }
}

template <class K, std::size_t n>
void kernel_rows(const Scale<n>& s, const std::vector<ChainCase<n>>& chains) {
  predicate_rows<K, n>(s);
  chain_rows<K, n>(chains, s.k, stab::Start::Minimal);
  chain_rows<K, n>(chains, s.k, stab::Start::NonMinimal);
}

std::vector<int> scales() {
  std::vector<int> out;
  if (const char* e = std::getenv("NVIS_STAB_SCALES"); e != nullptr && *e != '\0') {
    std::stringstream ss(e);
    for (std::string t; std::getline(ss, t, ',');) out.push_back(std::stoi(t));
    return out;
  }
  out.push_back(1);
  for (int k = 4; k <= 60; k += 4) out.push_back(k);
  return out;
}

template <std::size_t n>
void dimension() {
  if (n > gen::env_u64("NVIS_MAX_N", 5)) return;
  const std::size_t cases = gen::env_u64("NVIS_STAB_CASES", 200),
                    chains = gen::env_u64("NVIS_STAB_CHAINS", 2);
  for (int k : scales()) {
    const auto t0 = Clock::now();
    const Scale<n> s = make_scale<n>(k, cases);
    const auto cc = make_chains<n>(k, chains);
    kernel_rows<Double, n>(s, cc);
    kernel_rows<Mpfr<106>, n>(s, cc);
    kernel_rows<Mpfr<212>, n>(s, cc);
    kernel_rows<Filtered, n>(s, cc);
    kernel_rows<Exact, n>(s, cc);
    std::fprintf(stderr, "n=%zu k=%d done in %.1f s\n", n, k, ns_since(t0) * 1e-9);
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"nvis-stability: each kernel's failures and cost against the degeneracy scale"};
  std::string csv;
  app.add_option("csv", csv, "CSV file to write (default: standard output)");
  CLI11_PARSE(app, argc, argv);
  std::ofstream file;
  if (!csv.empty()) {
    file.open(csv);
    if (!file) {
      std::fprintf(stderr, "nvis-stability: cannot write %s\n", csv.c_str());
      return 1;
    }
    out_csv = &file;
  }
  *out_csv << "n,kernel,log2_scale,test,cases,failures,mismatches,ns_per_op,mean_vertices,stopped\n";
  dimension<2>();
  dimension<3>();
  dimension<4>();
  dimension<5>();
  return 0;
}
