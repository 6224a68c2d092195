#pragma once
// The arithmetic kernels behind one interface. Every kernel K provides:
//   K::name, K::certified
//   K::sign(f)                  sign of a polynomial f(As<T>) of input doubles
//   K::Vec<D>                   a vector of R^D (a line, a hyperplane, a ray)
//   K::make_vec<D>(f)           a vector from a polynomial map of input doubles
//   K::apply<DOut>(f, vecs...)  a vector from a polynomial map of vectors
//   K::sign_apply(f, vecs...)   sign of a polynomial of vectors
//   K::sign_dot(a, b)           sign of the inner product
//   K::sign_dots<D>(h, vs, out) sign_dot(h, v) for each v of a span
//   K::combine(h, r1, r2)       (h.r1) r2 - (h.r2) r1: where h cuts r1 r2
//   K::combine_all<D>(h, count, ends, table), only when uses_support<K>:
//                               combine(h, ends(c)) for every c, each told
//                               row c of table, the hyperplanes it lies on
//                               (support.hpp)
//   K::add, K::negate, K::approx
// Double and Mpfr<bits> may be wrong; Filtered and Exact never are, and
// always agree (docs/kernels.md).
#include "nvis/kernels/exact.hpp"
#include "nvis/kernels/filtered.hpp"
#include "nvis/kernels/floating_kernel.hpp"
