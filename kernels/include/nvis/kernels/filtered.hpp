#pragma once
// The Filtered kernel: certified signs at close to floating-point speed.
//
// Predicates on input doubles go through these stages (CGAL's and geogram's
// layering): a semi-static filter (PermDouble: the value and an a-priori
// error bound from the expression's permanent); when it fails on inputs it
// could bound, a modular zero test (modular.hpp), which settles exactly
// degenerate inputs at a fraction of an exact evaluation's cost; then
// interval arithmetic (CGAL::Interval_nt under one rounding-mode guard), and
// only when the interval contains zero, the exact evaluation of the Exact
// kernel. Each stage answers only when its answer is certain, so the answers
// are always Exact's.
//
// Vectors of the line space (lines, hyperplanes, constructed vertices) carry
// an interval approximation and a lazily computed exact value (lazy_exact.hpp);
// every sign is decided on the intervals when they exclude zero and on the
// exact values otherwise. The design and its reasons are in docs/kernels.md.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <memory>
#include <optional>
#include <span>
#include <tuple>
#include <vector>

#include "nvis/kernels/exact.hpp"
#include "nvis/kernels/interval.hpp"
#include "nvis/kernels/kernel.hpp"
#include "nvis/kernels/lazy_exact.hpp"
#include "nvis/kernels/modular.hpp"
#include "nvis/kernels/number_tag.hpp"
#include "nvis/kernels/perm_double.hpp"
#include "nvis/kernels/sign.hpp"
#include "nvis/kernels/support.hpp"

namespace nvis {

template <std::size_t D>
struct FilteredVec {
  std::array<Interval, D> iv;
  std::shared_ptr<const LazyExact<D>> ex;

  const ExactVector<D>& exact() const { return ex->get(); }
  // The tightest enclosure known: the exact value's once it is known, else
  // the one re-derived from the support once that was made, else iv.
  const std::array<Interval, D>& best() const {
    if (ex->evaluated()) return ex->tight();
    return ex->sharpened() ? ex->sharp() : iv;
  }
  // Re-derive the enclosure from the support (once); true when that made a
  // new one.
  bool sharpen() const { return !ex->evaluated() && ex->sharpen(); }
};

// How many signs each stage decided; for benchmarks and the fuzz reports.
struct FilterStats {
  unsigned long long static_hits = 0, interval_hits = 0, exact_calls = 0, modular_hits = 0;
};

inline FilterStats& filter_stats() {
  thread_local FilterStats s;
  return s;
}

struct Filtered {
  static constexpr const char* name = "filtered";
  static constexpr bool certified = true;
  // Determinant predicates may first try a column-maxima static filter
  // (geometry/orientation.hpp), cheaper than PermDouble's bookkeeping.
  static constexpr bool determinant_filter = true;
  // combine may be told the hyperplanes the new ray lies on (support.hpp).
  static constexpr bool uses_support = true;

  template <std::size_t D>
  using Vec = FilteredVec<D>;

  template <class F>
  static Sign sign(F&& f) {
    const PermDouble r = f(As<PermDouble>{});
    const double b = r.error_bound();
    if (std::fabs(r.v) > b && std::isfinite(r.v)) {
      ++filter_stats().static_hits;
      return sign_of(r.v);
    }
    if (r.v == 0 && r.p == 0) {  // every monomial is exactly zero
      ++filter_stats().static_hits;
      return Sign::Zero;
    }
    // A shallow expression (a 2x2 determinant) is cheaper in intervals than
    // modulo primes, and on small integers its interval is the exact point 0.
    const bool shallow = r.d <= shallow_depth;
    if (shallow)
      if (const auto s = interval_stage(f)) return *s;
    if (std::isfinite(r.p) && modular_zero(f, std::ilogb(r.p) + 2)) {
      ++filter_stats().modular_hits;
      return Sign::Zero;
    }
    if (!shallow)
      if (const auto s = interval_stage(f)) return *s;
    ++filter_stats().exact_calls;
    return Exact::sign(f);
  }

  // `f` is stored for the exact value, so it must own what it reads: capture
  // inputs by value.
  // An interval that overflowed is replaced at once by the enclosure of the
  // exact value (from_exact): left infinite, it would leave every later
  // sign to exact arithmetic (an n = 4 nvis-fuzz scene of frame
  // 2^-637 .. 2^976 decided no polar form of its lines by intervals).
  template <std::size_t D, class F>
  static Vec<D> make_vec(F f) {
    Vec<D> v;
    {
      RoundingGuard guard;
      v.iv = normalized<D>(f(As<Interval>{}));
    }
    if (!all_finite<D>(v.iv)) return from_exact<D>(Exact::make_vec<D>(f));
    v.ex = std::make_shared<const LazyExact<D>>(
        std::function<ExactVector<D>()>([f] { return Exact::make_vec<D>(f); }));
    return v;
  }

  template <std::size_t D>
  static Vec<D> from_exact(ExactVector<D> e) {
    Vec<D> v;
    v.iv = nvis::enclosure<D>(e);
    v.ex = std::make_shared<const LazyExact<D>>(std::move(e));
    return v;
  }

  // `f` is stored for the exact value: it must be stateless or own what it
  // captures.
  template <std::size_t DOut, class F, std::size_t... Ds>
  static Vec<DOut> apply(F f, const Vec<Ds>&... in) {
    Vec<DOut> out;
    {
      RoundingGuard guard;
      out.iv = normalized<DOut>(f(As<Interval>{}, in.best()...));
    }
    if (!all_finite<DOut>(out.iv)) return from_exact<DOut>(Exact::apply<DOut>(f, in.exact()...));
    out.ex = std::make_shared<const LazyExact<DOut>>(
        std::function<ExactVector<DOut>()>([f, ex = std::make_tuple(in.ex...)] {
          return std::apply([&f](const auto&... e) { return Exact::apply<DOut>(f, e->get()...); }, ex);
        }));
    return out;
  }

  // Intervals; when they are unsure and an operand can be re-derived from
  // its support, intervals again; exact last.
  template <class F, std::size_t... Ds>
  static Sign sign_apply(F f, const Vec<Ds>&... in) {
    if (const auto s = interval_apply(f, in...)) return *s;
    if ((in.sharpen() | ...))
      if (const auto s = interval_apply(f, in...)) return *s;
    ++filter_stats().exact_calls;
    return Exact::sign_apply(f, in.exact()...);
  }

  // The intervals' sign when they are sure of it, else none: for a caller
  // that can often decide without the dearer stages of sign_apply
  // (misses_grassmannian, which needs only one sure sign of each kind).
  template <class F, std::size_t... Ds>
  static std::optional<Sign> cheap_sign_apply(F f, const Vec<Ds>&... in) {
    return interval_apply(f, in...);
  }

  template <std::size_t D>
  static Sign sign_dot(const Vec<D>& a, const Vec<D>& b) {
    {
      RoundingGuard guard;
      if (const auto s = interval_dot<D>(a, b)) return *s;
    }
    return sign_dot_unsure<D>(a, b);
  }

  // sign_dot(h, v) for every v, under one rounding-mode switch (which costs
  // about as much as a 6-dimensional interval dot product).
  template <std::size_t D>
  static void sign_dots(const Vec<D>& h, std::span<const Vec<D>> vs, std::span<Sign> out) {
    std::size_t i = 0;
    while (i < vs.size()) {
      {
        RoundingGuard guard;
        for (; i < vs.size(); ++i) {
          const auto s = interval_dot<D>(h, vs[i]);
          if (!s) break;
          out[i] = *s;
        }
      }
      // An unsure sign sharpens or goes exact outside the guard.
      if (i < vs.size()) out[i] = sign_dot_unsure<D>(h, vs[i]), ++i;
    }
  }

  template <std::size_t D>
  static Vec<D> combine(const Vec<D>& h, const Vec<D>& r1, const Vec<D>& r2) {
    Vec<D> out;
    {
      RoundingGuard guard;
      out.iv = combined_iv<D>(h, r1, r2);
    }
    out.ex = std::make_shared<const LazyExact<D>>(h.ex, r1.ex, r2.ex, Support<D>{});
    return out;
  }

  // combine(h, r1, r2) for every c < count, where ends(c) gives the pair
  // (r1, r2), each told row c of `table`: the hyperplanes it lies on, from
  // which a later unsure sign re-derives its enclosure (null_vector.hpp).
  // These are a split's cut vertices: made under one rounding-mode switch,
  // their nodes in one allocation (LazyExactBlock, lazy_exact.hpp).
  template <std::size_t D, class Ends>
  static std::vector<Vec<D>> combine_all(const Vec<D>& h, std::size_t count, Ends&& ends,
                                         const std::shared_ptr<const SupportTable<D>>& table) {
    std::vector<Vec<D>> out(count);
    {
      RoundingGuard guard;
      for (std::size_t c = 0; c < count; ++c) {
        const auto& [r1, r2] = ends(c);
        out[c].iv = combined_iv<D>(h, r1, r2);
      }
    }
    const auto block = std::make_shared<LazyExactBlock<D>>(count);
    for (std::size_t c = 0; c < count; ++c) {
      const auto& [r1, r2] = ends(c);
      const Support<D> support{table, static_cast<std::uint32_t>(c)};
      out[c].ex = std::shared_ptr<const LazyExact<D>>(block, block->emplace(h.ex, r1.ex, r2.ex, support));
    }
    return out;
  }

  // A positive sum depends on the representatives, and a vector's interval
  // and its exact value are different positive multiples of one ray (a power
  // of two against a gcd), so summing the intervals would enclose another ray
  // than the exact sum (tests/test_fuzz_regressions.cpp). The sum is taken of
  // the exact values, and its interval derived from it.
  template <std::size_t D>
  static Vec<D> add(const Vec<D>& a, const Vec<D>& b) {
    return from_exact<D>(Exact::add<D>(a.exact(), b.exact()));
  }

  template <std::size_t D>
  static Vec<D> negate(const Vec<D>& a) {
    Vec<D> out;
    for (std::size_t i = 0; i < D; ++i) out.iv[i] = -a.best()[i];
    auto pa = a.ex;
    out.ex = std::make_shared<const LazyExact<D>>(
        std::function<ExactVector<D>()>([pa] { return Exact::negate<D>(pa->get()); }));
    return out;
  }

  template <std::size_t D>
  static std::array<double, D> approx(const Vec<D>& a) {
    if (a.ex->evaluated()) return Exact::approx<D>(a.exact());
    const auto& e = a.best();
    std::array<double, D> out;
    for (std::size_t i = 0; i < D; ++i) out[i] = (e[i].inf() + e[i].sup()) / 2;
    return out;
  }

  template <std::size_t D>
  static const ExactVector<D>& exact(const Vec<D>& a) {
    return a.exact();
  }

  // An interval enclosure of a positive multiple of the vector: what an
  // algorithm-level filter (visibility/region/region_filter.hpp) computes with
  // before it falls back to the kernel's own operations.
  template <std::size_t D>
  static std::array<Interval, D> enclosure(const Vec<D>& a) {
    return a.best();
  }

  // The enclosure the vector was made with: unlike enclosure(), not a
  // function of which exact values were evaluated since, so a filter that
  // computes its output from it gives the same doubles whatever ran before
  // (a lazy tree and the whole one, visibility/tree/lazy.hpp).
  template <std::size_t D>
  static std::array<Interval, D> first_enclosure(const Vec<D>& a) {
    return a.iv;
  }

 private:
  static constexpr int shallow_depth = 3;

  // Under a RoundingGuard.
  template <std::size_t D>
  static std::optional<Sign> interval_dot(const Vec<D>& a, const Vec<D>& b) {
    const IntervalSign s = interval_sign(dot_iv<D>(a.best(), b.best()));
    if (!s.certain) return std::nullopt;
    ++filter_stats().interval_hits;
    return s.sign;
  }

  template <std::size_t D>
  static Sign sign_dot_unsure(const Vec<D>& a, const Vec<D>& b) {
    // Both are sharpened (no short-circuit): either may be the loose one.
    const bool sharper_a = a.sharpen(), sharper_b = b.sharpen();
    if (sharper_a || sharper_b) {
      RoundingGuard guard;
      if (const auto s = interval_dot<D>(a, b)) return *s;
    }
    ++filter_stats().exact_calls;
    return Exact::sign_dot<D>(a.exact(), b.exact());
  }

  template <class F, std::size_t... Ds>
  static std::optional<Sign> interval_apply(F& f, const Vec<Ds>&... in) {
    RoundingGuard guard;
    const IntervalSign s = interval_sign(f(As<Interval>{}, in.best()...));
    if (!s.certain) return std::nullopt;
    ++filter_stats().interval_hits;
    return s.sign;
  }

  template <class F>
  static std::optional<Sign> interval_stage(F& f) {
    RoundingGuard guard;
    const IntervalSign s = interval_sign(f(As<Interval>{}));
    if (!s.certain) return std::nullopt;
    ++filter_stats().interval_hits;
    return s.sign;
  }

  // The enclosure of (h.r1) r2 - (h.r2) r1, rescaled; under a RoundingGuard.
  template <std::size_t D>
  static std::array<Interval, D> combined_iv(const Vec<D>& h, const Vec<D>& r1, const Vec<D>& r2) {
    const auto &hi = h.best(), &a = r1.best(), &b = r2.best();
    const Interval c1 = dot_iv<D>(hi, a);
    const Interval c2 = dot_iv<D>(hi, b);
    std::array<Interval, D> w;
    // A cut edge's ends are on opposite sides of h, and the intervals
    // usually know it: then both products take the cheap form.
    if (c1.inf() > 0 && c2.sup() < 0 && std::isfinite(c1.sup()) && std::isfinite(c2.inf())) {
      const Interval m2 = -c2;
      for (std::size_t i = 0; i < D; ++i) w[i] = times_positive(c1, b[i]) + times_positive(m2, a[i]);
    } else {
      for (std::size_t i = 0; i < D; ++i) w[i] = c1 * b[i] - c2 * a[i];
    }
    return normalized<D>(w);
  }

  template <std::size_t D>
  static Interval dot_iv(const std::array<Interval, D>& a, const std::array<Interval, D>& b) {
    Interval s = 0;
    for (std::size_t i = 0; i < D; ++i) s += a[i] * b[i];
    return s;
  }
};

static_assert(Kernel<Filtered>);

}  // namespace nvis
