// The differential kernel checker (CGAL's style): Filtered and Exact side by
// side on side/orientation and stabs, n = 2..5, on random, exactly degenerate
// (integer grids), near-degenerate (2^-40) and extreme-magnitude (1e+-300)
// inputs. Filtered must equal Exact; Double's disagreements are counted and
// printed, never asserted. NVIS_CHECK_CASES sets the cases per class and
// dimension (default 200), NVIS_SEED the seed (printed).
#include <rapidcheck.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>

#include "cases_ran.hpp"
#include "nvis/geometry/stabs.hpp"
#include "nvis/kernels/kernels.hpp"
#include "nvis/testing/inputs.hpp"

namespace {

using namespace nvis;
using gen::InputClass;

std::uint64_t seed() {
  static const std::uint64_t s = gen::printed_seed("test_kernel_agreement", 20261213);
  return s;
}

std::size_t cases() {
  return gen::check_cases();
}

gen::Rng rng_for(std::size_t n, InputClass c, std::size_t salt) {
  return gen::Rng(seed() * 1000003u + n * 101u + static_cast<std::size_t>(c) * 7u + salt);
}

template <std::size_t n>
Sign side_of(const std::array<HPoint<n>, n + 1>& rows, auto kernel_tag) {
  using K = typename decltype(kernel_tag)::type;
  Flat<n> f;
  for (std::size_t i = 0; i + 1 < n; ++i) f.points[i] = rows[i + 2];
  return side<K, n>(rows[0], rows[1], f);
}

template <std::size_t n>
void check_side(InputClass c) {
  gen::Rng rng = rng_for(n, c, 0);
  std::size_t double_wrong = 0, ran = 0;
  for (std::size_t i = 0; i < cases(); ++i) {
    const auto rows = gen::rows<n>(rng, c);
    const Sign exact = side_of<n>(rows, As<Exact>{});
    INFO("n=" << n << " class=" << to_string(c) << " case " << i);
    REQUIRE(side_of<n>(rows, As<Filtered>{}) == exact);
    REQUIRE(orientation<Filtered, n + 1>(rows) == orientation<Exact, n + 1>(rows));
    // Exactly degenerate inputs must be found degenerate.
    if (c == InputClass::Degenerate) REQUIRE(exact == Sign::Zero);
    double_wrong += side_of<n>(rows, As<Double>{}) != exact;
    ++ran;
  }
  std::printf("side  n=%zu %-10s double wrong on %zu of %zu\n", n, std::string(to_string(c)).c_str(),
              double_wrong, cases());
  nvis_test::require_ran(ran, "side");
}

template <class K, std::size_t n>
Stab stab_with(const gen::StabCase<n>& s) {
  return stabs<K, n>(s.p, s.q, make_face<K, n>(s.face));
}

template <std::size_t n>
void check_stabs(InputClass c) {
  gen::Rng rng = rng_for(n, c, 1);
  std::size_t double_wrong = 0, ran = 0;
  for (std::size_t i = 0; i < cases(); ++i) {
    const auto s = gen::stab_case<n>(rng, c);
    const Stab exact = stab_with<Exact, n>(s);
    INFO("n=" << n << " class=" << to_string(c) << " case " << i);
    REQUIRE(stab_with<Filtered, n>(s) == exact);
    // The degenerate line passes exactly through the boundary facet.
    if (c == InputClass::Degenerate) REQUIRE(exact == Stab::Boundary);
    try {
      double_wrong += stab_with<Double, n>(s) != exact;
    } catch (const Error&) {
      ++double_wrong;  // Double rejected a valid face
    }
    ++ran;
  }
  std::printf("stabs n=%zu %-10s double wrong on %zu of %zu\n", n, std::string(to_string(c)).c_str(),
              double_wrong, cases());
  nvis_test::require_ran(ran, "stabs");
}

// orientation() takes a determinant with one basis-vector row e_k among
// affine rows as its minor (geometry/orientation.hpp): it must have the sign
// of the full determinant, computed here directly in exact arithmetic, on
// every input class. In every other case the points share one coordinate
// j != k, as a wall's do, so that e_k is parallel to their hyperplane and
// the determinant is exactly zero.
template <std::size_t n>
void check_basis_row(InputClass c) {
  constexpr std::size_t N = n + 1;
  gen::Rng rng = rng_for(n, c, 2);
  std::size_t zeros = 0, double_wrong = 0;
  for (std::size_t i = 0; i < cases(); ++i) {
    auto rows = gen::rows<n>(rng, c);
    const std::size_t at = std::size_t(gen::uniform_int(rng, 0, n)),
                      k = std::size_t(gen::uniform_int(rng, 0, n - 1));
    if (i % 2 == 0) {
      const std::size_t j = (k + 1 + std::size_t(gen::uniform_int(rng, 0, n - 2))) % n;
      for (auto& r : rows) r[j] = rows[0][j];
    }
    rows[at] = basis_point<n>(k);
    const Sign full = Exact::sign([&rows](auto tag) {
      using T = typename decltype(tag)::type;
      return determinant<T, N>(rows);
    });
    INFO("n=" << n << " class=" << to_string(c) << " case " << i << " row " << at << " = e_" << k);
    REQUIRE(orientation<Filtered, N>(rows) == full);
    REQUIRE(orientation<Exact, N>(rows) == full);
    zeros += full == Sign::Zero;
    double_wrong += orientation<Double, N>(rows) != full;
  }
  std::printf("test_kernel_agreement: basis row, n=%zu %s: %zu exact zeros, Double wrong on %zu of %zu\n", n,
              std::string(to_string(c)).c_str(), zeros, double_wrong, cases());
  nvis_test::require_ran(cases(), "basis row");
  REQUIRE(zeros >= cases() / 2);
}

template <std::size_t... n>
void for_dimensions(auto f, std::index_sequence<n...>) {
  (f(std::integral_constant<std::size_t, n + 2>{}), ...);
}

}  // namespace

TEST_CASE("Filtered side equals Exact side on every input class, n = 2..5") {
  for (InputClass c : gen::all_classes)
    for_dimensions([c](auto n) { check_side<decltype(n)::value>(c); }, std::make_index_sequence<4>{});
}

TEST_CASE("orientation with a basis-vector row has the full determinant's sign, n = 2..5") {
  for (InputClass c : gen::all_classes)
    for_dimensions([c](auto n) { check_basis_row<decltype(n)::value>(c); }, std::make_index_sequence<4>{});
}

TEST_CASE("Filtered stabs equals Exact stabs on every input class, n = 2..5") {
  for (InputClass c : gen::all_classes)
    for_dimensions([c](auto n) { check_stabs<decltype(n)::value>(c); }, std::make_index_sequence<4>{});
}

// RapidCheck: doubles of any magnitude (mantissas of up to 21 bits times
// 2^-1000..2^1000, with exact zeros), and rows of small integers scaled by a
// power of two, which changes no sign; on the 3x3, 4x4 and 6x6 determinants.
double any_magnitude() {
  const int m = *rc::gen::inRange(-(1 << 20), 1 << 20);
  return std::ldexp(static_cast<double>(m), *rc::gen::inRange(-1000, 1000));
}

template <std::size_t N>
void property_rows() {
  REQUIRE(rc::check("Filtered orientation equals Exact at any magnitude", [] {
    std::array<std::array<double, N>, N> rows;
    for (auto& r : rows)
      for (auto& x : r) x = any_magnitude();
    RC_ASSERT((orientation<Filtered, N>(rows) == orientation<Exact, N>(rows)));
  }));
  REQUIRE(rc::check("orientation is unchanged by a power-of-two scaling of a row", [] {
    std::array<std::array<double, N>, N> rows;
    for (auto& r : rows)
      for (auto& x : r) x = static_cast<double>(*rc::gen::inRange(-8, 9));
    const int e = *rc::gen::inRange(-900, 900);
    const Sign before = orientation<Exact, N>(rows);
    for (auto& x : rows[0]) x = std::ldexp(x, e);
    RC_ASSERT((orientation<Filtered, N>(rows) == before));
    RC_ASSERT((orientation<Exact, N>(rows) == before));
  }));
}

TEST_CASE("Filtered equals Exact on any-magnitude and rescaled rows (RapidCheck)") {
  property_rows<3>();
  property_rows<4>();
  property_rows<6>();
}

// The modular zero test (the stage for exact degeneracies) must never call
// a nonzero value zero: a b - c d with c d one ulp-step away from a b
// (doubles products round to the same value, so both floating filters fail)
// and with c d exactly a b (rescaled by powers of two).
TEST_CASE("the modular stage tells exact zeros from one-ulp differences") {
  gen::Rng rng(seed());
  for (std::size_t i = 0; i < cases(); ++i) {
    const double a = gen::uniform(rng, 1, 2), b = gen::uniform(rng, 1, 2);
    const int k = static_cast<int>(gen::uniform_int(rng, -40, 40));
    const bool equal = i % 2 == 0;
    const double c = std::ldexp(a, k), d = equal ? std::ldexp(b, -k) : std::nextafter(std::ldexp(b, -k), 4.0);
    auto f = [a, b, c, d](auto tag) {
      using T = typename decltype(tag)::type;
      return T(a) * T(b) - T(c) * T(d);
    };
    INFO("a=" << a << " b=" << b << " c=" << c << " d=" << d);
    REQUIRE(modular_zero(f, 3) == equal);
    REQUIRE(Filtered::sign(f) == Exact::sign(f));
    REQUIRE((Exact::sign(f) == Sign::Zero) == equal);
  }
  nvis_test::require_ran(cases(), "modular stage");
}
