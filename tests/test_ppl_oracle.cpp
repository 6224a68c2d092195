// Independent reference: the Parma Polyhedra Library (PPL 1.2, GMP
// integers; testing/include/nvis/testing/ppl_reference.hpp), n = 2..5, line
// spaces of dimension D = 3, 6, 10, 15. The reference rebuilds every cone
// from the input doubles (exact rationals scaled by powers of two to
// integers; no rounding) and lets PPL's double description find its rays and
// facets, so it shares no code with nvis's polytopes.
//   minimal_polytope (Theorem 4, Sect. 4.3.5) on random, integer-grid (the
//     five configurations of face_pair_cases.hpp), shared-vertex, touching,
//     coplanar and 2^-k-perturbed face pairs: the configuration, the pairs
//     the cut makes, each pair's cone with PPL's rays, facets and incidences,
//     or for a pair overlapping on H_A ^ H_B pointed parts covering PPL's
//     cone with disjoint interiors; the faces nvis refuses are those whose
//     points span no hyperplane;
//   split: chains of splits of those cones, both parts, Exact and Filtered,
//     by random hyperplanes, hyperplanes through one or two vertices, a
//     facet's own, the ridge of two facets and flats' duals, against PPL's
//     cone cut by h >= 0 and h <= 0 (a part PPL finds lower-dimensional must
//     be missing);
//   Cone::hull on random generator sets (doubles, small integers with
//     repeats and positive combinations, sets with a line or in a
//     hyperplane): PPL's rays and facets, or the error for the cone PPL finds
//     not pointed or not full-dimensional.
// Pairs per family (ten families) and split chains per pair: 12 and up to
// 4 chains of 4 splits at n = 2; 6, 4 of 3 at n = 3; 2, 2 of 2 at n = 4
// ([slow]: 14 minutes under the sanitizers); at n = 5 ([slow]: cones of up
// to 16,000 facets) one pair per family without the both-cut one, one
// split, Exact only. Hulls: 80, 48 and 24 generator sets for D = 3, 6, 10,
// 12 for D = 15 ([slow]). NVIS_SEED sets the seed (printed); a run that
// compared no cone fails.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "nvis/geometry/line_space.hpp"
#include "nvis/kernels/kernels.hpp"
#include "nvis/polytope/minimal_polytope.hpp"
#include "nvis/polytope/split.hpp"
#include "nvis/testing/error_rule.hpp"
#include "nvis/testing/face_pair_cases.hpp"
#include "nvis/testing/inputs.hpp"
#include "nvis/testing/ppl_reference.hpp"

namespace {

using nvis::Exact;
using nvis::Filtered;
using nvis::Point;
using nvis::oracle::ConeData;
using nvis::oracle::IntVec;
using nvis::oracle::RatVec;
namespace oracle = nvis::oracle;
namespace PPL = Parma_Polyhedra_Library;

template <std::size_t n>
using Pts = std::vector<Point<n>>;

template <std::size_t n>
constexpr std::size_t D = nvis::line_space_dim<n>;

std::uint64_t seed() {
  static const std::uint64_t s = nvis::gen::printed_seed("test_ppl_oracle", 20261222);
  return s;
}

nvis::gen::Rng& rng() {
  static nvis::gen::Rng r(seed());
  return r;
}

// Each test case draws from its own stream, so that it runs the same cases
// alone or after the others.
void reseed(std::uint64_t salt) {
  rng().seed(seed() * 1000003u + salt);
}

int pick(int lo, int hi) {
  return static_cast<int>(nvis::gen::uniform_int(rng(), lo, hi));
}

template <std::size_t n>
std::vector<RatVec> rats(const Pts<n>& pts) {
  std::vector<RatVec> out;
  for (const auto& p : pts) out.push_back(oracle::to_rat(p));
  return out;
}

// ---------------------------------------------------------------- face pairs

template <std::size_t n>
Point<n> grid_point(int r) {
  Point<n> p;
  for (auto& x : p) x = pick(-r, r);
  return p;
}

// a0 + sum c_j (a_j - a0), small integer c_j: a grid point of H_A.
template <std::size_t n>
Point<n> in_plane_of(const Pts<n>& a) {
  Point<n> p = a[0];
  for (std::size_t j = 1; j < n; ++j) {
    const int c = pick(-2, 2);
    for (std::size_t i = 0; i < n; ++i) p[i] += c * (a[j][i] - a[0][i]);
  }
  return p;
}

template <std::size_t n>
struct FacePair {
  Pts<n> a, b;
};

// B shares its first k points with A.
template <std::size_t n>
FacePair<n> shared_vertex_pair() {
  FacePair<n> p;
  for (std::size_t i = 0; i < n; ++i) p.a.push_back(grid_point<n>(4));
  const std::size_t k = static_cast<std::size_t>(pick(1, static_cast<int>(n) - 1));
  for (std::size_t i = 0; i < n; ++i) p.b.push_back(i < k ? p.a[i] : grid_point<n>(4));
  return p;
}

// B has `on` of its n points in H_A (n: coplanar, n-1: a facet on H_A).
template <std::size_t n>
FacePair<n> touching_pair(std::size_t on) {
  FacePair<n> p;
  for (std::size_t i = 0; i < n; ++i) p.a.push_back(grid_point<n>(4));
  for (std::size_t i = 0; i < n; ++i) p.b.push_back(i < on ? in_plane_of<n>(p.a) : grid_point<n>(4));
  return p;
}

// One point of B moved by 2^-k along one axis (exact in doubles: the grid's
// coordinates are below 2^7 and k <= 40).
template <std::size_t n>
FacePair<n> perturbed_pair() {
  FacePair<n> p = pick(0, 1) ? shared_vertex_pair<n>() : touching_pair<n>(n - 1);
  const std::size_t i = static_cast<std::size_t>(pick(0, static_cast<int>(n) - 1));
  const std::size_t axis = static_cast<std::size_t>(pick(0, static_cast<int>(n) - 1));
  const double d = std::ldexp(pick(0, 1) ? 1.0 : -1.0, -pick(1, 40));
  p.b[i][axis] += d;
  return p;
}

// Random dyadic points of [-1, 1]^n with `bits`-bit numerators: full
// doubles for n <= 3; for n >= 4 20 bits, as 53-bit ones made one n = 4 pair
// take 12 s (the cones' exact vertices, and PPL's, of thousands of bits).
template <std::size_t n>
Pts<n> random_simplex(int bits) {
  Pts<n> pts(n);
  for (auto& p : pts)
    for (auto& x : p)
      x = std::ldexp(static_cast<double>(nvis::gen::uniform_int(rng(), -(1ll << bits), 1ll << bits)), -bits);
  return pts;
}

// At n = 5 a pair whose faces both cut the other's hyperplane is drawn
// again (up to 20 times): PPL takes about 5 s for the cone of each of its
// four pairs (64 to 81 lines spanning a cone with a 6-dimensional lineality
// space), the budget of the whole n = 5 run.
template <std::size_t n>
FacePair<n> random_pair() {
  const int bits = n <= 3 ? 52 : 20;
  for (int tries = 0;; ++tries) {
    FacePair<n> p{random_simplex<n>(bits), random_simplex<n>(bits)};
    if (n < 5 || tries == 20) return p;
    const auto ha = oracle::hyperplane(rats<n>(p.a)), hb = oracle::hyperplane(rats<n>(p.b));
    if (!ha || !hb) return p;
    const auto a_on_b = oracle::occupied(rats<n>(p.a), *hb), b_on_a = oracle::occupied(rats<n>(p.b), *ha);
    if (!(a_on_b[0] && a_on_b[2] && b_on_a[0] && b_on_a[2])) return p;
  }
}

// The integer-grid configurations of face_pair_cases.hpp, with extra points.
template <std::size_t n>
FacePair<n> grid_pair(nvis::testing::Kind kind) {
  const std::size_t extra = n <= 3   ? static_cast<std::size_t>(pick(0, 2))
                            : n == 4 ? static_cast<std::size_t>(pick(0, 1))
                                     : 0;
  const auto c = nvis::testing::make_case<n>(rng(), kind, extra);
  return {c.a, c.b};
}

// ------------------------------------------------------------------ tallies

struct Tally {
  std::size_t pairs = 0, refused = 0, coplanar = 0, overlapping = 0, cones = 0, splits = 0, empty_parts = 0;
  std::size_t hulls = 0, hull_errors = 0;
};

// --------------------------------------------------------- minimal polytope

// "" when the pair's cones are the reference generators' cone (one pointed
// cone, or pointed parts covering it).
template <std::size_t n, class K>
std::string compare_pair(const std::vector<nvis::LineCone<K, n>>& cones, const ConeData& data) {
  if (data.lines == 0) {
    if (cones.size() != 1) return std::to_string(cones.size()) + " parts for a pointed cone";
    return oracle::compare_cone<D<n>, K>(cones[0], data, true);
  }
  if (cones.size() < 2) return "one cone for a cone that holds a line";
  return oracle::compare_pieces<D<n>, K>(cones, data, true);
}

// Could the pair's cones be the reference cone? Every vertex in it, and the
// same number of vertices when it is pointed: cheap, to find the
// candidate that compare_pair then checks in full.
template <std::size_t n, class K>
bool may_match(const std::vector<nvis::LineCone<K, n>>& cones, const ConeData& data) {
  for (const auto& c : cones) {
    if (data.lines == 0 && c.num_vertices() != data.rays.size()) return false;
    for (const auto& v : c.vertices()) {
      const IntVec x = oracle::int_vec<D<n>>(K::exact(v));
      for (const auto& f : data.facets)
        if (sgn(oracle::dot(f, x)) < 0) return false;
    }
  }
  return true;
}

// Each nvis pair matches a distinct reference pair (nvis orders the parts by
// the sign of its own hyperplane covectors, which the reference does not
// know, so the match is by content).
template <std::size_t n, class K>
void compare_pairs(const nvis::MinimalPolytope<K, n>& mp, const oracle::ReferencePairs& ref, Tally& t) {
  std::vector<ConeData> data;
  for (const auto& g : ref.generators) data.push_back(oracle::cone_data(oracle::cone_of(g, D<n>)));
  std::vector<bool> used(ref.generators.size(), false);
  for (std::size_t i = 0; i < mp.pairs.size(); ++i) {
    std::string why = "no reference pair holds its vertices";
    for (std::size_t j = 0; j < data.size(); ++j) {
      if (used[j] || !may_match<n, K>(mp.pairs[i], data[j])) continue;
      if (!(why = compare_pair<n, K>(mp.pairs[i], data[j])).empty()) continue;
      used[j] = true;
      t.overlapping += data[j].lines > 0;
      break;
    }
    INFO("kernel " << K::name << ", pair " << i << ": " << why);
    CHECK(why.empty());
    t.cones += mp.pairs[i].size();
  }
}

// ---------------------------------------------------------------------- split

IntVec small_vector(std::size_t d) {
  IntVec v(d);
  for (auto& x : v) x = pick(-4, 4);
  return v;
}

// x - (x . u / u . u) u, times u . u: orthogonal to u.
IntVec orthogonal_to(const IntVec& x, const IntVec& u) {
  const mpz_class uu = oracle::dot(u, u), xu = oracle::dot(x, u);
  IntVec out(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) out[i] = uu * x[i] - xu * u[i];
  return out;
}

template <std::size_t Dim>
IntVec as_int(const nvis::ExactVector<Dim>& v) {
  return IntVec(v.begin(), v.end());
}

// A splitting hyperplane of one of six kinds for the cone.
template <std::size_t n>
IntVec split_plane(const nvis::LineCone<Exact, n>& c, const Pts<n>& pool) {
  const auto vertex = [&] {
    return as_int<D<n>>(c.vertex(static_cast<std::size_t>(pick(0, int(c.num_vertices()) - 1))));
  };
  const auto facet = [&] {
    return as_int<D<n>>(c.facet(static_cast<std::size_t>(pick(0, int(c.num_facets()) - 1))));
  };
  switch (pick(0, 5)) {
    case 0:
      return small_vector(D<n>);
    case 1:
      return orthogonal_to(small_vector(D<n>), vertex());
    case 2: {
      const IntVec v1 = vertex(), v2 = orthogonal_to(vertex(), v1);
      return orthogonal_to(orthogonal_to(small_vector(D<n>), v1), v2);
    }
    case 3: {
      IntVec f = facet();
      if (pick(0, 1))
        for (auto& x : f) x = -x;
      return f;
    }
    case 4: {
      IntVec f = facet();
      const IntVec g = facet();
      for (std::size_t i = 0; i < f.size(); ++i) f[i] -= g[i];
      return f;
    }
    default: {
      std::array<nvis::HPoint<n>, n - 1> flat;
      for (auto& p : flat)
        p = nvis::homogeneous<n>(pool[static_cast<std::size_t>(pick(0, int(pool.size()) - 1))]);
      return as_int<D<n>>(nvis::flat_vec<Exact, n>(flat, 1));
    }
  }
}

template <std::size_t Dim>
nvis::ExactVector<Dim> exact_vec(const IntVec& v) {
  const IntVec p = oracle::primitive(v);
  nvis::ExactVector<Dim> out;
  for (std::size_t i = 0; i < Dim; ++i) out[i] = p[i];
  return out;
}

// The same cone in Filtered's vectors, without stored edges (so Filtered's
// split derives the edges it cuts where Exact's reads them).
template <std::size_t Dim>
nvis::Cone<Dim, Filtered> filtered_copy(const nvis::Cone<Dim, Exact>& c) {
  std::vector<Filtered::Vec<Dim>> vs, fs;
  for (const auto& v : c.vertices()) vs.push_back(Filtered::from_exact<Dim>(v));
  for (const auto& f : c.facets()) fs.push_back(Filtered::from_exact<Dim>(f));
  return nvis::Cone<Dim, Filtered>(std::move(vs), std::move(fs), c.incidence());
}

// One part of a split against PPL's cut of the cone on that side.
template <std::size_t Dim, class K>
void check_part(const std::optional<nvis::Cone<Dim, K>>& part, const ConeData& ref, int s, Tally& t) {
  INFO("kernel " << K::name << ", side " << s << ", PPL dimension " << ref.affine);
  if (ref.affine < Dim) {
    CHECK(!part);
    t.empty_parts += 1;
    return;
  }
  REQUIRE(part);
  const std::string why = oracle::compare_cone<Dim, K>(*part, ref, true);
  INFO(why);
  CHECK(why.empty());
}

// `steps` splits, each of a part of the previous one, Exact's, and
// Filtered's when asked (its split derives the edges it cuts and computes
// the cut vertices all at once, combine_all).
template <std::size_t n>
void check_split_chain(nvis::LineCone<Exact, n> c, const Pts<n>& pool, int steps, bool filtered, Tally& t) {
  for (int s = 0; s < steps; ++s) {
    const IntVec h = split_plane<n>(c, pool);
    if (oracle::is_zero(h)) continue;
    const auto he = exact_vec<D<n>>(h);
    PPL::C_Polyhedron cone = oracle::ppl_of<D<n>, Exact>(c);
    cone.minimized_constraints();  // once, not in each cut's copy
    const ConeData pos = oracle::cone_data(oracle::cut(cone, h, 1)),
                   neg = oracle::cone_data(oracle::cut(cone, h, -1));
    INFO("split " << s << " of a cone of " << c.num_vertices() << " vertices");
    const auto e = nvis::split(c, he);
    check_part<D<n>, Exact>(e.positive, pos, 1, t);
    check_part<D<n>, Exact>(e.negative, neg, -1, t);
    if (filtered) {
      const auto f = nvis::split(filtered_copy<D<n>>(c), Filtered::from_exact<D<n>>(he));
      check_part<D<n>, Filtered>(f.positive, pos, 1, t);
      check_part<D<n>, Filtered>(f.negative, neg, -1, t);
    }
    ++t.splits;
    const bool both = e.positive && e.negative;
    const auto& next = both ? (pick(0, 1) ? e.positive : e.negative) : (e.positive ? e.positive : e.negative);
    if (!next) return;
    c = *next;
  }
}

// ----------------------------------------------------------- one face pair

template <std::size_t n>
bool faces_valid(const FacePair<n>& p, std::optional<nvis::Face<n>>& A, std::optional<nvis::Face<n>>& B) {
  const bool ref_ok =
      oracle::hyperplane(rats<n>(p.a)).has_value() && oracle::hyperplane(rats<n>(p.b)).has_value();
  try {
    A = nvis::make_face<Exact, n>(p.a);
    B = nvis::make_face<Exact, n>(p.b);
  } catch (const nvis::Error& e) {
    INFO("make_face refused a face: " << e.rule());
    CHECK(!ref_ok);
    return false;
  }
  CHECK(ref_ok);
  return ref_ok;
}

// How much of each case to check, per dimension.
struct Budget {
  std::size_t per_family;  // pairs of each family
  bool filtered;           // Filtered's minimal polytope and splits too
  int steps;               // splits per chain
  std::size_t chains;      // chains per pair, from its first cones
  bool interior_both;      // the family with both faces cut
};

template <std::size_t n>
void check_pair(const FacePair<n>& p, const Budget& budget, Tally& t) {
  std::optional<nvis::Face<n>> A, B;
  if (!faces_valid<n>(p, A, B)) return void(++t.refused);
  const auto ref = oracle::reference_pairs(rats<n>(p.a), rats<n>(p.b));
  ++t.pairs;
  if (ref.configuration == "coplanar") {
    ++t.coplanar;
    CHECK(nvis_test::rule_of([&] { nvis::minimal_polytope<Exact, n>(*A, *B); }) == "faces.coplanar");
    return;
  }
  const auto mp = nvis::minimal_polytope<Exact, n>(*A, *B);
  CHECK(std::string(nvis::to_string(mp.configuration)) == ref.configuration);
  REQUIRE(mp.pairs.size() == ref.generators.size());
  compare_pairs<n, Exact>(mp, ref, t);
  if (budget.filtered) compare_pairs<n, Filtered>(nvis::minimal_polytope<Filtered, n>(*A, *B), ref, t);
  Pts<n> pool = p.a;
  pool.insert(pool.end(), p.b.begin(), p.b.end());
  const auto cones = mp.polytopes();
  for (std::size_t i = 0; i < std::min(budget.chains, cones.size()); ++i)
    check_split_chain<n>(cones[i], pool, budget.steps, budget.filtered, t);
}

template <std::size_t n>
FacePair<n> draw(int family) {
  switch (family) {
    case 0:
      return random_pair<n>();
    case 1:
      return shared_vertex_pair<n>();
    case 2:
      return touching_pair<n>(n - 1);
    case 3:
      return touching_pair<n>(n);
    case 4:
      return perturbed_pair<n>();
    default:
      return grid_pair<n>(nvis::testing::all_kinds[static_cast<std::size_t>(family - 5) % 5]);
  }
}

constexpr const char* kFamilies[] = {
    "random",       "shared vertex",   "touching",           "coplanar",        "2^-k perturbed",
    "grid regular", "grid boundary B", "grid boundary both", "grid interior A", "grid interior both"};

void print_pairs(std::size_t n, const Tally& t) {
  std::printf(
      "test_ppl_oracle: n=%zu: %zu face pairs (%zu coplanar, %zu refused), %zu cones (%zu overlapping "
      "pairs), %zu "
      "splits (%zu parts missing)\n",
      n, t.pairs, t.coplanar, t.refused, t.cones, t.overlapping, t.splits, t.empty_parts);
}

template <std::size_t n>
void check_minimal_polytopes(const Budget& budget) {
  reseed(n);
  Tally t;
  for (int family = 0; family < 10; ++family) {
    if (!budget.interior_both && family == 9) continue;
    for (std::size_t k = 0; k < budget.per_family; ++k) {
      INFO("n = " << n << ", family " << kFamilies[family] << ", case " << k);
      check_pair<n>(draw<n>(family), budget, t);
    }
  }
  print_pairs(n, t);
  // A run whose draws were all refused or coplanar checked no cone.
  REQUIRE(t.cones > 0);
  REQUIRE(t.splits > 0);
}

// ----------------------------------------------------------------------- hull

template <std::size_t Dim>
std::array<double, Dim> double_vector(bool integer) {
  std::array<double, Dim> v;
  for (auto& x : v) x = integer ? pick(-3, 3) : nvis::gen::uniform(rng(), -1, 1);
  return v;
}

// Generators of one of five kinds: random doubles with a positive first
// coordinate (pointed); small integers with repeats, zero and positive
// combinations; the same with a generator and its opposite (a line);
// orthogonal to a vector (not full-dimensional).
template <std::size_t Dim>
std::vector<std::array<double, Dim>> generator_set(int kind, std::size_t m) {
  std::vector<std::array<double, Dim>> g;
  for (std::size_t i = 0; i < m; ++i) {
    g.push_back(double_vector<Dim>(kind != 0));
    if (kind != 2) g.back()[0] = std::fabs(g.back()[0]) + 1;
  }
  if (kind >= 1) {
    g.push_back(g[0]);
    g.push_back({});
    auto sum = g[0];
    for (std::size_t i = 0; i < Dim; ++i) sum[i] += g[1][i];
    g.push_back(sum);
  }
  if (kind == 2)
    for (auto& x : g.emplace_back(g[1])) x = -x;
  if (kind == 3) {
    const auto u = double_vector<Dim>(true);
    IntVec ui(u.begin(), u.end());
    if (oracle::is_zero(ui)) ui[0] = 1;
    for (auto& v : g) {
      const IntVec w = orthogonal_to(IntVec(v.begin(), v.end()), ui);
      for (std::size_t i = 0; i < Dim; ++i) v[i] = w[i].get_d();
    }
  }
  return g;
}

template <class K, std::size_t Dim>
void check_hull(const std::vector<std::array<double, Dim>>& gens, const ConeData& ref, Tally& t) {
  std::vector<typename K::template Vec<Dim>> vs;
  for (const auto& g : gens) vs.push_back(nvis::gen::kernel_vec<K, Dim>(g));
  const std::string want =
      ref.affine < Dim ? "cone.not_full_dimensional" : (ref.lines > 0 ? "cone.not_pointed" : "");
  INFO("kernel " << K::name << ", " << gens.size() << " generators, PPL: dimension " << ref.affine << ", "
                 << ref.lines << " lines");
  if (!want.empty()) {
    CHECK(nvis_test::rule_of([&] { nvis::Cone<Dim, K>::hull(vs); }) == want);
    t.hull_errors += 1;
    return;
  }
  const std::string why = oracle::compare_cone<Dim, K>(nvis::Cone<Dim, K>::hull(vs), ref, true);
  INFO(why);
  CHECK(why.empty());
  ++t.hulls;
}

template <std::size_t Dim>
void check_hulls(std::size_t per_kind, std::size_t extra) {
  reseed(100 + Dim);
  Tally t;
  for (int kind = 0; kind < 4; ++kind)
    for (std::size_t k = 0; k < per_kind; ++k) {
      const auto gens = generator_set<Dim>(kind, Dim + 1 + k % (extra + 1));
      std::vector<IntVec> ints;
      for (const auto& g : gens) ints.push_back(oracle::primitive(oracle::to_rat(g)));
      const ConeData ref = oracle::cone_data(oracle::cone_of(ints, Dim));
      INFO("D = " << Dim << ", kind " << kind << ", case " << k);
      check_hull<Exact, Dim>(gens, ref, t);
      check_hull<Filtered, Dim>(gens, ref, t);
    }
  std::printf("test_ppl_oracle: D=%zu: %zu hulls and %zu refusals, Exact and Filtered\n", Dim, t.hulls,
              t.hull_errors);
  REQUIRE(t.hulls > 0);
  REQUIRE(t.hull_errors > 0);
}

// Two standard simplices, in z = 0 and z = 1.
template <std::size_t n>
Pts<n> standard_simplex(double h) {
  Pts<n> pts;
  for (std::size_t i = 0; i < n; ++i) {
    Point<n> p{};
    if (i > 0) p[i - 1] = 1;
    p[n - 1] = h;
    pts.push_back(p);
  }
  return pts;
}

// The f-vector of the two standard simplices' minimal polytope from PPL's
// double description alone.
template <std::size_t n>
std::vector<std::size_t> standard_f_vector() {
  const auto ref = oracle::reference_pairs(rats<n>(standard_simplex<n>(0)), rats<n>(standard_simplex<n>(1)));
  REQUIRE(ref.generators.size() == 1);
  return oracle::f_vector(oracle::cone_data(oracle::cone_of(ref.generators[0], D<n>)));
}

}  // namespace

TEST_CASE("PPL: minimal polytopes and split chains, n = 2", "[ppl]") {
  check_minimal_polytopes<2>({12, true, 4, 4, true});
}

TEST_CASE("PPL: minimal polytopes and split chains, n = 3", "[ppl]") {
  check_minimal_polytopes<3>({6, true, 3, 4, true});
}

// [slow]: 18 s in Release, minutes at -O0 under the sanitizers.
TEST_CASE("PPL: minimal polytopes and split chains, n = 4", "[ppl][slow]") {
  check_minimal_polytopes<4>({2, true, 2, 2, true});
}

// Cut 4-simplices span cones of thousands of facets (test_minimal_polytope:
// about 16,000 for two random ones), so n = 5 leaves out the kind with both
// faces cut, and takes one pair per family.
TEST_CASE("PPL: minimal polytopes and split chains, n = 5", "[ppl][slow]") {
  check_minimal_polytopes<5>({1, false, 1, 1, false});
}

TEST_CASE("PPL: Cone::hull on random generators, D = 3, 6, 10", "[ppl]") {
  check_hulls<3>(20, 6);
  check_hulls<6>(12, 4);
  check_hulls<10>(6, 3);
}

TEST_CASE("PPL: Cone::hull on random generators, D = 15", "[ppl][slow]") {
  check_hulls<15>(3, 2);
}

// test_minimal_polytope pins the f-vectors of two standard simplices
// (n = 3, 4; "the issue's"); PPL's rays and facets, with a face lattice
// computed here from their incidences, give the same.
TEST_CASE("PPL: the f-vectors of the standard simplices' minimal polytopes", "[ppl]") {
  CHECK(standard_f_vector<3>() == std::vector<std::size_t>{9, 30, 47, 36, 12});
  CHECK(standard_f_vector<4>() == std::vector<std::size_t>{16, 108, 406, 940, 1392, 1316, 760, 240, 32});
}
