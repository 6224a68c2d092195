// The enclosure Filtered re-derives for a cut vertex from the hyperplanes it
// lies on (support.hpp, null_vector.hpp): it must hold a positive multiple
// of the vertex's exact value, and be refused when the hyperplanes do not
// determine the ray or the witness cannot orient it.
#include <catch2/catch.hpp>
#include <random>

#include "nvis/kernels/kernels.hpp"
#include "nvis/kernels/null_vector.hpp"
#include "nvis/polytope/split.hpp"

using namespace nvis;

namespace {

template <std::size_t D>
Support<D> support_of(std::vector<std::array<Interval, D>> planes, std::uint32_t witness,
                      std::vector<std::uint32_t> on) {
  auto t = std::make_shared<SupportTable<D>>();
  t->planes = std::move(planes);
  t->words = (t->planes.size() + 63) / 64;
  t->witness = {witness};
  t->on.assign(t->words, 0);
  for (const std::uint32_t i : on) t->on[i / 64] |= std::uint64_t{1} << (i % 64);
  return Support<D>{t, 0};
}

// Could x enclose a positive multiple of e? Every 2x2 minor of (x, e) may
// be zero, and x's sign is e's on e's largest coordinate.
template <std::size_t D>
bool holds_positive_multiple(const std::array<Interval, D>& x, const ExactVector<D>& e) {
  const auto ei = enclosure<D>(e);
  std::size_t k = 0;
  for (std::size_t i = 0; i < D; ++i)
    if (abs(e[i]) > abs(e[k])) k = i;
  RoundingGuard guard;
  for (std::size_t i = 0; i < D; ++i) {
    const Interval m = x[i] * ei[k] - x[k] * ei[i];
    if (m.inf() > 0 || m.sup() < 0) return false;
  }
  return sgn(e[k]) > 0 ? x[k].inf() > 0 : x[k].sup() < 0;
}

// A random vector through the centre of the cone's vertices (up to
// rounding), so that the split usually cuts.
template <std::size_t D>
FilteredVec<D> through_centre(std::mt19937& rng, const Cone<D, Filtered>& c) {
  std::uniform_real_distribution<double> u(-1, 1);
  std::array<double, D> m{}, r;
  for (const auto& v : c.vertices()) {
    const auto a = Filtered::approx<D>(v);
    double s = 0;
    for (double x : a) s = std::max(s, std::fabs(x));
    for (std::size_t i = 0; i < D; ++i) m[i] += a[i] / s;
  }
  double rm = 0, mm = 0;
  for (std::size_t i = 0; i < D; ++i) r[i] = u(rng), rm += r[i] * m[i], mm += m[i] * m[i];
  for (std::size_t i = 0; i < D; ++i) r[i] -= rm / mm * m[i];
  return Filtered::make_vec<D>([r](auto tag) {
    using T = typename decltype(tag)::type;
    std::array<T, D> out;
    for (std::size_t i = 0; i < D; ++i) out[i] = T(r[i]);
    return out;
  });
}

}  // namespace

TEST_CASE("null_vector: the meet of D - 1 hyperplanes, oriented by the witness") {
  using I = Interval;
  const std::vector<std::array<I, 3>> planes{
      {I(1), I(0), I(0)}, {I(0), I(1), I(0)}, {I(0), I(0), I(1)}, {I(0), I(0), I(-1)}};
  const auto up = null_vector<3>(support_of<3>(planes, 2, {0, 1}));
  REQUIRE(up);
  CHECK((*up)[2].inf() > 0);
  CHECK(((*up)[0].inf() == 0 && (*up)[0].sup() == 0));
  const auto down = null_vector<3>(support_of<3>(planes, 3, {1, 0}));
  REQUIRE(down);
  CHECK((*down)[2].sup() < 0);
  // One plane does not determine a ray; a witness through the ray orients nothing.
  CHECK_FALSE(null_vector<3>(support_of<3>(planes, 2, {0})));
  CHECK_FALSE(null_vector<3>(support_of<3>(planes, 0, {0, 1})));
  // A repeated plane adds no rank.
  CHECK_FALSE(null_vector<3>(support_of<3>(planes, 2, {0, 0})));
}

TEST_CASE("Filtered's re-derived enclosures of cut vertices hold their exact rays, n = 3") {
  constexpr std::size_t D = 6;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<FilteredVec<D>> gens;
  for (int g = 0; g < 12; ++g) {
    std::array<double, D> a;
    a[0] = 1;
    for (std::size_t i = 1; i < D; ++i) a[i] = u(rng);
    gens.push_back(Filtered::make_vec<D>([a](auto tag) {
      using T = typename decltype(tag)::type;
      std::array<T, D> out;
      for (std::size_t i = 0; i < D; ++i) out[i] = T(a[i]);
      return out;
    }));
  }
  auto cone = Cone<D, Filtered>::hull(gens);
  std::size_t sharpened = 0;
  for (int step = 0; step < 25; ++step) {
    auto parts = split(cone, through_centre<D>(rng, cone));
    auto& next = parts.positive && (!parts.negative || step % 2) ? parts.positive : parts.negative;
    REQUIRE(next);
    for (const auto& v : next->vertices()) {
      v.sharpen();
      if (!v.ex->sharpened()) continue;
      ++sharpened;
      REQUIRE(holds_positive_multiple<D>(v.ex->sharp(), v.exact()));
    }
    cone = *next;
  }
  CHECK(sharpened > 50);
}
