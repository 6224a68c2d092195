#pragma once
// The Exact kernel: every sign computed exactly. Predicates on input doubles
// run with CGAL's Mpzf (exact sums and products of dyadic numbers, no heap
// traffic for small values: the fastest exact type measured here, see
// docs/benchmarks.md); vectors of the line space are primitive GMP integer
// vectors (exact_vector.hpp), which keeps constructed vertices bounded.
#include <CGAL/Mpzf.h>

#include <array>
#include <cstddef>
#include <optional>
#include <span>

#include "nvis/kernels/exact_enclosure.hpp"
#include "nvis/kernels/exact_vector.hpp"
#include "nvis/kernels/kernel.hpp"
#include "nvis/kernels/number_tag.hpp"
#include "nvis/kernels/sign.hpp"

namespace nvis {

struct Exact {
  static constexpr const char* name = "exact";
  static constexpr bool certified = true;

  template <std::size_t D>
  using Vec = ExactVector<D>;

  template <class F>
  static Sign sign(F&& f) {
    return static_cast<Sign>(static_cast<int>(CGAL::sign(f(As<CGAL::Mpzf>{}))));
  }

  template <std::size_t D, class F>
  static Vec<D> make_vec(F&& f) {
    return primitive_from_dyadic<D>(f(As<CGAL::Mpzf>{}));
  }

  template <std::size_t DOut, class F, std::size_t... Ds>
  static Vec<DOut> apply(F f, const Vec<Ds>&... in) {
    Vec<DOut> out = f(As<mpz_class>{}, in...);
    make_primitive(out);
    return out;
  }

  template <class F, std::size_t... Ds>
  static Sign sign_apply(F f, const Vec<Ds>&... in) {
    return static_cast<Sign>(sgn(mpz_class(f(As<mpz_class>{}, in...))));
  }

  // sign_apply when its first, cheap stage decides (always, here).
  template <class F, std::size_t... Ds>
  static std::optional<Sign> cheap_sign_apply(F f, const Vec<Ds>&... in) {
    return sign_apply(f, in...);
  }

  template <std::size_t D>
  static Sign sign_dot(const Vec<D>& a, const Vec<D>& b) {
    return static_cast<Sign>(sgn(exact_dot<D>(a, b)));
  }

  // sign_dot(h, v) for every v (one call per classification of a split).
  template <std::size_t D>
  static void sign_dots(const Vec<D>& h, std::span<const Vec<D>> vs, std::span<Sign> out) {
    for (std::size_t i = 0; i < vs.size(); ++i) out[i] = sign_dot<D>(h, vs[i]);
  }

  template <std::size_t D>
  static Vec<D> combine(const Vec<D>& h, const Vec<D>& r1, const Vec<D>& r2) {
    return exact_combine<D>(h, r1, r2);
  }

  template <std::size_t D>
  static Vec<D> add(const Vec<D>& a, const Vec<D>& b) {
    Vec<D> out;
    for (std::size_t i = 0; i < D; ++i) out[i] = a[i] + b[i];
    make_primitive(out);
    return out;
  }

  template <std::size_t D>
  static Vec<D> negate(const Vec<D>& a) {
    Vec<D> out;
    for (std::size_t i = 0; i < D; ++i) out[i] = -a[i];
    return out;
  }

  // The nearest doubles after a common scaling by a power of two, so that
  // vectors whose integers exceed the double range still round sensibly.
  template <std::size_t D>
  static std::array<double, D> approx(const Vec<D>& a) {
    const long shift = static_cast<long>(bit_length<D>(a)) - 60;
    std::array<double, D> out;
    for (std::size_t i = 0; i < D; ++i) {
      mpz_class x = a[i];
      if (shift > 0) mpz_tdiv_q_2exp(x.get_mpz_t(), x.get_mpz_t(), static_cast<mp_bitcnt_t>(shift));
      out[i] = x.get_d();
    }
    return out;
  }

  template <std::size_t D>
  static const Vec<D>& exact(const Vec<D>& a) {
    return a;
  }

  // A tight interval enclosure of a positive multiple (as Filtered's).
  template <std::size_t D>
  static std::array<Interval, D> enclosure(const Vec<D>& a) {
    return nvis::enclosure<D>(a);
  }
  template <std::size_t D>
  static std::array<Interval, D> first_enclosure(const Vec<D>& a) {
    return nvis::enclosure<D>(a);
  }
};

static_assert(Kernel<Exact>);

}  // namespace nvis
