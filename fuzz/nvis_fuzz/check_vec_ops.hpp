#pragma once
// The kernels' vector operations on chains of constructions, as the split
// uses them: lines p ^ q and flat hyperplanes h_F from the pool, then a plan
// of combine / add / negate steps on earlier vectors (any vector may play the
// hyperplane or a ray, so "a hyperplane through a vertex" (combine(v, h, g))
// and repeated constructions from constructions arise), with sign_dot probes
// against earlier vectors after every step. Filtered must equal Exact on
// every sign and on every exact value; every Filtered interval must enclose
// the sign of its exact coordinate; combine(h, r1, r2) . h must be zero.
#include <cstddef>
#include <string>
#include <vector>

#include "nvis/algebra/products.hpp"
#include "nvis/geometry/line_space.hpp"
#include "nvis_fuzz/check_predicates.hpp"

namespace nvis::fuzz {

struct VecStep {
  unsigned op;           // 0 combine(v[a], v[b], v[c]), 1 add(v[a], v[b]), 2 negate(v[a])
  std::size_t a, b, c;
  std::vector<std::size_t> probes;  // earlier vectors to dot the result with
};

template <std::size_t n>
struct VecPlan {
  std::vector<std::array<HPoint<n>, 2>> lines;
  std::vector<Flat<n>> flats;
  std::vector<VecStep> steps;
  std::string describe() const {
    std::string s = "lines {";
    for (const auto& l : lines) s += hex(l[0]) + "^" + hex(l[1]) + " ";
    s += "} flats {";
    for (const auto& f : flats) {
      for (const auto& p : f.points) s += hex(p);
      s += (f.orientation > 0 ? "+ " : "- ");
    }
    s += "} steps {";
    for (const auto& t : steps)
      s += std::to_string(t.op) + "(" + std::to_string(t.a) + "," + std::to_string(t.b) + "," + std::to_string(t.c) + ") ";
    return s + "}";
  }
};

template <std::size_t n>
VecPlan<n> random_vec_plan(Source& src, const Pool<n>& pool) {
  VecPlan<n> plan;
  const auto pick = [&] { return homogeneous<n>(pool.pts[src.below(pool.pts.size())]); };
  const std::size_t nl = 1 + src.below(4), nf = 1 + src.below(4);
  for (std::size_t i = 0; i < nl; ++i) plan.lines.push_back({pick(), pick()});
  for (std::size_t i = 0; i < nf; ++i) {
    Flat<n> f;
    for (auto& p : f.points) p = pick();
    f.orientation = src.chance(2) ? 1 : -1;
    plan.flats.push_back(f);
  }
  std::size_t count = nl + nf;
  const std::size_t ns = src.below(9);
  for (std::size_t i = 0; i < ns; ++i, ++count) {
    VecStep t{static_cast<unsigned>(src.below(4)) % 3, src.below(count), src.below(count), src.below(count), {}};
    for (std::size_t p = 0, np = 1 + src.below(3); p < np; ++p) t.probes.push_back(src.below(count));
    plan.steps.push_back(t);
  }
  return plan;
}

template <class K, std::size_t n>
struct VecRun {
  std::vector<typename K::template Vec<line_space_dim<n>>> vecs;
  std::vector<Sign> signs;  // the probes' signs, then the combine identities
};

template <class K, std::size_t n>
VecRun<K, n> run_vec_plan(const VecPlan<n>& plan) {
  constexpr std::size_t D = line_space_dim<n>;
  VecRun<K, n> r;
  for (const auto& l : plan.lines) r.vecs.push_back(line_vec<K, n>(l[0], l[1]));
  for (const auto& f : plan.flats) r.vecs.push_back(flat_vec<K, n>(f.points, f.orientation));
  for (const auto& t : plan.steps) {
    const auto &va = r.vecs[t.a], &vb = r.vecs[t.b], &vc = r.vecs[t.c];
    if (t.op == 0) r.vecs.push_back(K::template combine<D>(va, vb, vc));
    if (t.op == 1) r.vecs.push_back(K::template add<D>(va, vb));
    if (t.op == 2) r.vecs.push_back(K::template negate<D>(va));
    for (auto p : t.probes) r.signs.push_back(K::template sign_dot<D>(r.vecs.back(), r.vecs[p]));
    if (t.op == 0) r.signs.push_back(K::template sign_dot<D>(r.vecs[t.a], r.vecs.back()));
  }
  return r;
}

template <std::size_t D>
bool interval_encloses(const FilteredVec<D>& v) {
  const auto& e = v.exact();
  for (std::size_t i = 0; i < D; ++i) {
    const int s = sgn(e[i]);
    if ((v.iv[i].inf() > 0 && s <= 0) || (v.iv[i].sup() < 0 && s >= 0)) return false;
    if (v.iv[i].inf() == 0 && v.iv[i].sup() == 0 && s != 0) return false;
  }
  return true;
}

template <std::size_t n>
void check_vec_plan(Source& src, Report& rep, const Pool<n>& pool) {
  const auto plan = random_vec_plan<n>(src, pool);
  const auto e = run_vec_plan<Exact, n>(plan);
  const auto f = run_vec_plan<Filtered, n>(plan);
  const auto d = run_vec_plan<Double, n>(plan);
  const std::string check = named<n>("vec_chain");
  rep.ran(check);
  for (std::size_t i = 0; i < e.signs.size(); ++i) {
    if (f.signs[i] != e.signs[i])
      rep.fail(check, "sign " + std::to_string(i) + ": filtered " + to_string(f.signs[i]) + ", exact " +
                          to_string(e.signs[i]) + " on " + plan.describe());
    if (d.signs[i] != e.signs[i]) rep.double_disagrees(check);
  }
  for (std::size_t i = 0; i < e.vecs.size(); ++i) {
    if (f.vecs[i].exact() != e.vecs[i])
      rep.fail(check, "vector " + std::to_string(i) + ": filtered's exact value differs on " + plan.describe());
    if (!interval_encloses(f.vecs[i]))
      rep.fail(check, "vector " + std::to_string(i) + ": interval excludes the exact sign on " + plan.describe());
  }
  std::size_t at = 0;  // the combine identities are exactly zero
  for (const auto& t : plan.steps) {
    at += t.probes.size();
    if (t.op == 0 && e.signs[at++] != Sign::Zero)
      rep.fail(check, "combine(h, r1, r2) . h is not zero on " + plan.describe());
  }
}

// Theorem 1 read through sign_apply: every coordinate of L ^ L is zero for a
// line, and Filtered equals Exact on sums of lines (which meet or not).
template <std::size_t n>
void check_decomposable(Source& src, Report& rep, const Pool<n>& pool) {
  if constexpr (n >= 3) {
    constexpr std::size_t D = line_space_dim<n>, N = n + 1;
    const auto pick = [&] { return homogeneous<n>(pool.pts[src.below(pool.pts.size())]); };
    const std::array<HPoint<n>, 4> pts{pick(), pick(), pick(), pick()};
    const bool sum = src.chance(2);
    const std::size_t coord = src.below(binomial(N, 4));
    const auto mm = [coord](auto tag, const auto& v) {
      using T = typename decltype(tag)::type;
      Bivector<N, T> m;
      for (std::size_t i = 0; i < D; ++i) m.c[i] = v[i];
      return wedge(m, m).c[coord];
    };
    const auto eval = [&](auto k) {
      using K = typename decltype(k)::type;
      auto l = line_vec<K, n>(pts[0], pts[1]);
      if (sum) l = K::template add<D>(l, line_vec<K, n>(pts[2], pts[3]));
      return K::sign_apply(mm, l);
    };
    const auto describe = [&] { return "points " + hex(pts[0]) + hex(pts[1]) + hex(pts[2]) + hex(pts[3]); };
    compare_signs(rep, named<n>("decomposable"), eval, describe);
    if (!sum && eval(KernelTag<Exact>{}) != Sign::Zero)
      rep.fail(named<n>("theorem1"), "L ^ L is not zero for the line " + describe());
  }
}

// apply: the wedge of two point vectors is the line p ^ q (as rays).
template <std::size_t n>
void check_apply(Source& src, Report& rep, const Pool<n>& pool) {
  constexpr std::size_t D = line_space_dim<n>, N = n + 1;
  const auto p = homogeneous<n>(pool.pts[src.below(pool.pts.size())]);
  const auto q = homogeneous<n>(pool.pts[src.below(pool.pts.size())]);
  const auto point = [](const HPoint<n>& h) {
    return [h](auto tag) {
      using T = typename decltype(tag)::type;
      return to_vector<T>(h).c;
    };
  };
  const auto join = [](auto tag, const auto& a, const auto& b) {
    using T = typename decltype(tag)::type;
    return wedge(Vector<N, T>(a), Vector<N, T>(b)).c;
  };
  const auto fl = Filtered::apply<D>(join, Filtered::make_vec<N>(point(p)), Filtered::make_vec<N>(point(q)));
  const auto el = Exact::apply<D>(join, Exact::make_vec<N>(point(p)), Exact::make_vec<N>(point(q)));
  rep.ran(named<n>("apply"));
  if (el != line_vec<Exact, n>(p, q) || fl.exact() != el || !interval_encloses(fl))
    rep.fail(named<n>("apply"), "apply(p ^ q) differs from line_vec on " + hex(p) + hex(q));
}

}  // namespace nvis::fuzz
