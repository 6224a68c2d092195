// The table of shared planes (plane_table.hpp), n = 2..5: the key of a
// hyperplane (plane_key.hpp) must be a function of its exact ray, the same
// from the intervals as from the exact value, in Filtered and in Exact, for
// both orientations and for every flat through other points of the same
// flat; same_flat (flat.hpp) must tell whether two flats coincide exactly.
// On random, integer-grid (exactly coincident flats), near-coincident
// (2^-40), extreme-magnitude and axis-aligned decimal inputs (the walls of
// bench_hidden). NVIS_CHECK_CASES sets the cases per class and dimension
// (default 200), NVIS_SEED the seed (printed).
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "cases_ran.hpp"
#include "nvis/geometry/flat.hpp"
#include "nvis/geometry/line_space.hpp"
#include "nvis/kernels/kernels.hpp"
#include "nvis/testing/inputs.hpp"
#include "nvis/visibility/tree/plane_key.hpp"

namespace {

using namespace nvis;

std::uint64_t seed() {
  static const std::uint64_t s = gen::printed_seed("test_plane_key", 20261220);
  return s;
}

std::size_t cases() {
  return gen::check_cases();
}

enum class FlatClass { Random, Grid, Near, Extreme, Axis };

constexpr const char* to_string(FlatClass c) {
  constexpr const char* names[] = {"random", "grid", "near", "extreme", "axis"};
  return names[static_cast<int>(c)];
}

template <std::size_t n>
using Pts = std::array<HPoint<n>, n - 1>;

// Two sets of n - 1 points: on one flat for Grid and Axis (exactly), for
// Near the second set moved by 2^-40, else independent.
template <std::size_t n>
std::pair<Pts<n>, Pts<n>> flats(gen::Rng& rng, FlatClass c) {
  Pts<n> f, g;
  if (c == FlatClass::Grid || c == FlatClass::Near) {
    const gen::Plane<n> h = gen::random_plane<n>(rng, true);
    for (std::size_t i = 0; i + 1 < n; ++i) {
      Point<n> p = h.base, q = h.base;
      // Combinations of n - 2 of the directions: an (n-2)-flat.
      for (std::size_t d = 0; d + 2 < n; ++d) {
        const double a = double(gen::uniform_int(rng, -1000, 1000)),
                     b = double(gen::uniform_int(rng, -1000, 1000));
        for (std::size_t k = 0; k < n; ++k) {
          p[k] += a * h.dirs[d][k];
          q[k] += b * h.dirs[d][k];
        }
      }
      f[i] = homogeneous<n>(p);
      g[i] = homogeneous<n>(c == FlatClass::Near ? gen::nudge<n>(rng, q) : q);
    }
  } else if (c == FlatClass::Axis) {
    // Points of a wall's grid, 1.5 / 8 apart, in one plane z = 0.4.
    for (std::size_t i = 0; i + 1 < n; ++i) {
      Point<n> p{}, q{};
      for (std::size_t k = 0; k + 1 < n; ++k) {
        p[k] = -0.25 + double(gen::uniform_int(rng, 0, 8)) * (1.5 / 8);
        q[k] = -0.25 + double(gen::uniform_int(rng, 0, 8)) * (1.5 / 8);
      }
      p[n - 1] = q[n - 1] = 0.4;
      f[i] = homogeneous<n>(p);
      g[i] = homogeneous<n>(q);
    }
  } else {
    const double s = c == FlatClass::Extreme ? gen::extreme_scale(rng) : 1.0;
    for (std::size_t i = 0; i + 1 < n; ++i) {
      f[i] = homogeneous<n>(gen::scaled<n>(gen::random_point<n>(rng), s));
      g[i] = homogeneous<n>(gen::scaled<n>(gen::random_point<n>(rng), s));
    }
  }
  return {f, g};
}

template <std::size_t n>
bool spans_flat(const Pts<n>& f) {
  const auto v = Exact::exact(flat_vec<Exact, n>(f, 1));
  for (const auto& x : v)
    if (sgn(x) != 0) return true;
  return false;
}

// Do the flats coincide? Their primitive exact hyperplanes agree up to sign.
template <std::size_t n>
bool exactly_same(const Pts<n>& f, const Pts<n>& g) {
  const auto a = Exact::exact(flat_vec<Exact, n>(f, 1)), b = Exact::exact(flat_vec<Exact, n>(g, 1));
  ExactVector<line_space_dim<n>> minus_b;
  for (std::size_t i = 0; i < b.size(); ++i) minus_b[i] = -b[i];
  return a == b || a == minus_b;
}

bool same_key(const detail::PlaneKey& a, const detail::PlaneKey& b) {
  return a.first == b.first && a.ratio == b.ratio;
}

template <std::size_t n>
void check_class(FlatClass c) {
  constexpr std::size_t D = line_space_dim<n>;
  gen::Rng rng(seed() * 1000003u + n * 101u + static_cast<std::size_t>(c) * 7u);
  std::size_t checked = 0, by_intervals = 0, coincident = 0;
  for (std::size_t i = 0; i < cases(); ++i) {
    const auto [f, g] = flats<n>(rng, c);
    if (!spans_flat<n>(f) || !spans_flat<n>(g)) continue;
    INFO("n=" << n << " class=" << to_string(c) << " case " << i);
    ++checked;
    const auto hf = flat_vec<Filtered, n>(f, 1);
    const std::uint64_t key = plane_key<Filtered, D>(hf);
    REQUIRE(plane_key<Exact, D>(flat_vec<Exact, n>(f, 1)) == key);
    REQUIRE(plane_key<Filtered, D>(flat_vec<Filtered, n>(f, -1)) == key);
    REQUIRE(plane_key<Exact, D>(flat_vec<Exact, n>(f, -1)) == key);
    std::optional<detail::PlaneKey> fast;
    {
      RoundingGuard guard;
      fast = detail::interval_key<D>(Filtered::enclosure(hf));
    }
    if (fast) {
      ++by_intervals;
      REQUIRE(same_key(*fast, detail::exact_key<D>(Filtered::exact(hf))));
    }
    const bool same = exactly_same<n>(f, g);
    coincident += same;
    REQUIRE(same_flat<Filtered, n>(f, g) == same);
    REQUIRE(same_flat<Exact, n>(f, g) == same);
    REQUIRE(same_flat<Filtered, n>(g, f) == same);
    if (same) REQUIRE(plane_key<Filtered, D>(flat_vec<Filtered, n>(g, 1)) == key);
  }
  std::printf("test_plane_key: n=%zu %s: %zu flats, %zu keyed by intervals, %zu pairs coincident\n", n,
              to_string(c), checked, by_intervals, coincident);
  nvis_test::require_ran(checked, "plane key");
  // Each class must exercise what it is for.
  if (c == FlatClass::Grid) REQUIRE(coincident == checked);
  if (c == FlatClass::Near) REQUIRE(coincident == 0);
  // The intervals decide the keys of tight enclosures: an exact value is
  // then never within their width of a boundary of the key.
  if (c != FlatClass::Extreme) REQUIRE(by_intervals == checked);
}

// The key's definition in exact rationals: the first index whose |h_i|
// exceeds c max |h_j|, and floor(2^24 h_k / h_i + s).
template <std::size_t D>
detail::PlaneKey reference_key(const ExactVector<D>& v) {
  const mpq_class c(detail::key_share), s(detail::key_shift), scale(mpz_class(1) << detail::key_bits);
  mpq_class max = 0;
  for (const auto& x : v) max = std::max(max, mpq_class(abs(x)));
  detail::PlaneKey out{0};
  while (mpq_class(abs(v[out.first])) <= c * max) ++out.first;
  for (std::size_t k = 0; k < D; ++k) {
    const mpq_class t = scale * mpq_class(v[k]) / mpq_class(v[out.first]) + s;
    mpz_class q;
    mpz_fdiv_q(q.get_mpz_t(), t.get_num_mpz_t(), t.get_den_mpz_t());
    out.ratio[k] = q.get_si();
  }
  return out;
}

// Exact values on the key's boundaries, whose enclosures straddle them, so
// that the intervals cannot decide and the exact value must: |h_0| = c |h_1|
// (h_0 is not the first index), and a ratio with 2^24 h_1 / h_0 + s = m.
template <std::size_t D>
std::vector<ExactVector<D>> boundary_vectors(gen::Rng& rng) {
  const mpz_class c_num(std::ldexp(detail::key_share, 53)), s_num(std::ldexp(detail::key_shift, 54));
  std::vector<ExactVector<D>> out;
  for (int i = 0; i < 20; ++i) {
    ExactVector<D> a, b;
    for (std::size_t k = 0; k < D; ++k) a[k] = b[k] = gen::uniform_int(rng, -1000, 1000);
    const mpz_class m = gen::uniform_int(rng, -(1 << 23), 1 << 23);
    a[0] = c_num * 3 + (i % 2);  // |a_0| = c |a_1| for even i
    a[1] = mpz_class(3) << 53;
    b[0] = mpz_class(1) << 78;
    b[1] = m * (mpz_class(1) << 54) - s_num;
    if (i % 3 == 0)
      for (auto& x : b) x = -x;
    for (auto* v : {&a, &b}) {
      make_primitive(*v);
      out.push_back(*v);
    }
  }
  return out;
}

template <std::size_t D>
void check_boundaries() {
  gen::Rng rng(seed() * 31u + D);
  std::size_t by_exact = 0;
  for (const auto& v : boundary_vectors<D>(rng)) {
    const detail::PlaneKey ref = reference_key<D>(v);
    REQUIRE(same_key(detail::exact_key<D>(v), ref));
    const auto f = Filtered::from_exact<D>(v);
    std::optional<detail::PlaneKey> fast;
    {
      RoundingGuard guard;
      fast = detail::interval_key<D>(Filtered::enclosure(f));
    }
    by_exact += !fast;
    if (fast) REQUIRE(same_key(*fast, ref));
    REQUIRE(plane_key<Filtered, D>(f) == detail::hash_key(ref, D));
    REQUIRE(plane_key<Exact, D>(v) == detail::hash_key(ref, D));
  }
  std::printf("test_plane_key: D=%zu boundaries: %zu of 40 keyed exactly\n", D, by_exact);
  REQUIRE(by_exact > 0);
}

template <std::size_t n>
void check_all() {
  for (const FlatClass c :
       {FlatClass::Random, FlatClass::Grid, FlatClass::Near, FlatClass::Extreme, FlatClass::Axis})
    check_class<n>(c);
}

}  // namespace

TEST_CASE("plane keys are functions of the exact ray, and same_flat is exact, n = 2") {
  check_all<2>();
}
TEST_CASE("plane keys are functions of the exact ray, and same_flat is exact, n = 3") {
  check_all<3>();
}
TEST_CASE("plane keys are functions of the exact ray, and same_flat is exact, n = 4") {
  check_all<4>();
}
TEST_CASE("plane keys are functions of the exact ray, and same_flat is exact, n = 5") {
  check_all<5>();
}
TEST_CASE("plane keys on their boundaries come from the exact value") {
  check_boundaries<3>();
  check_boundaries<6>();
  check_boundaries<10>();
  check_boundaries<15>();
}
