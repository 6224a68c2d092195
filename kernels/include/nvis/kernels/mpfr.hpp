#pragma once
// Mpfr<bits>: the floating kernel with MPFR numbers of about `bits` binary
// digits (Boost.Multiprecision). It answers like Double, with more bits; the
// stability benchmarks use it to show that more precision moves the failure
// threshold but does not remove it.
#include <boost/multiprecision/mpfr.hpp>

#include "nvis/kernels/floating_kernel.hpp"
#include "nvis/kernels/kernel.hpp"

namespace nvis {

template <unsigned Bits>
struct MpfrName {
  static constexpr const char* value = Bits == 106 ? "mpfr106" : (Bits == 212 ? "mpfr212" : "mpfr");
};

// Boost's mpfr backend counts decimal digits; 0.30103 decimal digits per bit.
template <unsigned Bits>
using MpfrNumber =
    boost::multiprecision::number<boost::multiprecision::mpfr_float_backend<(Bits * 30103u) / 100000u + 1u>,
                                  boost::multiprecision::et_off>;

template <unsigned Bits>
using Mpfr = FloatingKernel<MpfrNumber<Bits>, MpfrName<Bits>>;

static_assert(Kernel<Mpfr<106>>);

}  // namespace nvis
