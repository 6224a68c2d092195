#pragma once
// Exact vectors of the line space and of its dual: integer vectors kept
// primitive (coordinates divided by their gcd). A ray or an oriented
// hyperplane is only defined up to a positive factor, so the primitive vector
// is a canonical representative, and its bit length is bounded by that of the
// Cramer minors of the input hyperplanes that define it, however long the
// chain of constructions that produced it (docs/kernels.md).
#include <gmpxx.h>

#include <CGAL/Mpzf.h>

#include <array>
#include <cstddef>
#include <algorithm>

#include "nvis/kernels/sign.hpp"

namespace nvis {

template <std::size_t D>
using ExactVector = std::array<mpz_class, D>;

template <std::size_t D>
void make_primitive(ExactVector<D>& v) {
  mpz_class g = 0;
  for (const auto& x : v) {
    mpz_gcd(g.get_mpz_t(), g.get_mpz_t(), x.get_mpz_t());
    if (g == 1) return;
  }
  if (g == 0) return;
  for (auto& x : v) mpz_divexact(x.get_mpz_t(), x.get_mpz_t(), g.get_mpz_t());
}

// Dyadic values (Mpzf, exact images of doubles and of their sums and products)
// scaled by one positive power of two to integers, then made primitive.
template <std::size_t D>
ExactVector<D> primitive_from_dyadic(const std::array<CGAL::Mpzf, D>& in) {
  std::array<mpq_class, D> q;
  mpz_class den = 1;
  for (std::size_t i = 0; i < D; ++i) {
    q[i] = static_cast<mpq_class>(in[i]);
    // Denominators are powers of two, so the largest is their lcm.
    if (q[i].get_den() > den) den = q[i].get_den();
  }
  ExactVector<D> out;
  for (std::size_t i = 0; i < D; ++i) {
    mpz_class s = den / q[i].get_den();
    out[i] = q[i].get_num() * s;
  }
  make_primitive(out);
  return out;
}

template <std::size_t D>
mpz_class exact_dot(const ExactVector<D>& a, const ExactVector<D>& b) {
  mpz_class s = 0;
  for (std::size_t i = 0; i < D; ++i) mpz_addmul(s.get_mpz_t(), a[i].get_mpz_t(), b[i].get_mpz_t());
  return s;
}

// The point of the segment r1 r2 on the hyperplane h: (h.r1) r2 - (h.r2) r1.
// It is a positive combination of r1 and r2 when h.r1 > 0 > h.r2.
template <std::size_t D>
ExactVector<D> exact_combine(const ExactVector<D>& h, const ExactVector<D>& r1, const ExactVector<D>& r2) {
  const mpz_class c1 = exact_dot(h, r1);
  const mpz_class c2 = exact_dot(h, r2);
  ExactVector<D> out;
  for (std::size_t i = 0; i < D; ++i) {
    out[i] = c1 * r2[i];
    mpz_submul(out[i].get_mpz_t(), c2.get_mpz_t(), r1[i].get_mpz_t());
  }
  make_primitive(out);
  return out;
}

template <std::size_t D>
std::size_t bit_length(const ExactVector<D>& v) {
  std::size_t b = 0;
  for (const auto& x : v) b = std::max(b, mpz_sizeinbase(x.get_mpz_t(), 2));
  return b;
}

}  // namespace nvis
