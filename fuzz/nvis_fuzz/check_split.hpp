#pragma once
// Split chains (Bajaj-Pascucci) of up to 30 splits from a minimal polytope,
// by hyperplanes aimed at the degenerate cases: through a vertex, through an
// edge's two ends, a facet's own hyperplane (either orientation), a flat's
// hyperplane h_F from pool points (through input vertices when the flat
// meets them), and a random combination. Each step keeps one part. Filtered
// must produce Exact's parts (canonical.hpp) and both must pass the
// validator on every intermediate polytope; Double runs the same chain and is
// counted when it differs or produces an invalid cone, and must not crash.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "nvis/polytope/split.hpp"
#include "nvis/testing/validate.hpp"
#include "nvis_fuzz/canonical.hpp"
#include "nvis_fuzz/check_minimal_polytope.hpp"
#include "nvis_fuzz/check_vec_ops.hpp"

namespace nvis::fuzz {

// What one step does, decided before any kernel runs so that all three run
// the same chain. Vertex and facet indices are into the canonical (sorted)
// order for the certified kernels and taken modulo the count for Double.
template <std::size_t n>
struct SplitStep {
  unsigned kind;  // 0 through a vertex, 1 through an edge's ends, 2 a facet, 3 a flat, 4 a random combination
  std::size_t u, w, facet;
  Flat<n> f1, f2, f3;
  bool negate, keep_positive;
};

template <std::size_t n>
Flat<n> random_flat(Source& src, const Pool<n>& pool) {
  Flat<n> f;
  for (auto& p : f.points) p = homogeneous<n>(pool.pts[src.below(pool.pts.size())]);
  f.orientation = src.chance(2) ? 1 : -1;
  return f;
}

template <std::size_t n>
SplitStep<n> random_split_step(Source& src, const Pool<n>& pool) {
  return {static_cast<unsigned>(src.below(5)),
          src.below(1 << 16),
          src.below(1 << 16),
          src.below(1 << 16),
          random_flat<n>(src, pool),
          random_flat<n>(src, pool),
          random_flat<n>(src, pool),
          src.chance(2),
          src.chance(2)};
}

template <class K, std::size_t n>
typename K::template Vec<line_space_dim<n>> split_hyperplane(const SplitStep<n>& s, const LineCone<K, n>& c) {
  constexpr std::size_t D = line_space_dim<n>;
  using Vec = typename K::template Vec<D>;
  std::vector<std::uint32_t> vo(c.num_vertices()), fo(c.num_facets());
  if constexpr (K::certified) {
    vo = sorted_order<D, K>(c.vertices());
    fo = sorted_order<D, K>(c.facets());
  } else {
    for (std::uint32_t i = 0; i < vo.size(); ++i) vo[i] = i;
    for (std::uint32_t i = 0; i < fo.size(); ++i) fo[i] = i;
  }
  const Vec& u = c.vertex(vo[s.u % vo.size()]);
  const Vec& w = c.vertex(vo[s.w % vo.size()]);
  const Vec g1 = flat_vec<K, n>(s.f1.points, s.f1.orientation),
            g2 = flat_vec<K, n>(s.f2.points, s.f2.orientation),
            g3 = flat_vec<K, n>(s.f3.points, s.f3.orientation);
  Vec h = g1;
  if (s.kind == 0) h = K::combine(u, g1, g2);
  if (s.kind == 1) h = K::combine(w, K::combine(u, g1, g2), K::combine(u, g2, g3));
  if (s.kind == 2) h = c.facet(fo[s.facet % fo.size()]);
  if (s.kind == 4) h = K::combine(g3, g1, g2);
  return s.negate ? K::negate(h) : h;
}

template <class K, std::size_t n>
std::optional<LineCone<K, n>> split_step(const SplitStep<n>& s, const LineCone<K, n>& c) {
  auto parts = split(c, split_hyperplane<K, n>(s, c));
  auto& first = s.keep_positive ? parts.positive : parts.negative;
  auto& second = s.keep_positive ? parts.negative : parts.positive;
  return first ? std::move(first) : std::move(second);
}

template <std::size_t n>
std::string describe_step(const SplitStep<n>& s) {
  return "kind " + std::to_string(s.kind) + " u " + std::to_string(s.u) + " w " + std::to_string(s.w) +
         " facet " + std::to_string(s.facet) + (s.negate ? " negated" : "") +
         (s.keep_positive ? " keep +" : " keep -") + " flats " + hex(s.f1.points[0]) + "...";
}

// Double's step, on Double's own chain: counted when it throws, loses the
// part, differs in size from Exact's or is invalid. It goes on from an invalid
// part too, since Double must never crash or loop on what it produced.
template <std::size_t n>
std::optional<LineCone<Double, n>> double_step(Report& rep, const SplitStep<n>& s,
                                               const LineCone<Double, n>& d, const LineCone<Exact, n>& e) {
  try {
    auto dn = split_step<Double, n>(s, d);
    if (!dn) {
      rep.double_disagrees(named<n>("split_lost"));
      return dn;
    }
    if (dn->num_vertices() != e.num_vertices() || dn->num_facets() != e.num_facets())
      rep.double_disagrees(named<n>("split_shape"));
    if (!validate(*dn).ok()) rep.double_disagrees(named<n>("split_invalid"));
    return dn;
  } catch (const std::exception&) {
    rep.double_disagrees(named<n>("split_throws"));
    return std::nullopt;
  }
}

// Chains stop growing the polytope past this many vertices (a split can add
// p(N-p) of them), so that a case stays in milliseconds; Double's own chain
// is dropped once it grows four times past it.
template <std::size_t n>
inline constexpr std::size_t kMaxChainVertices = n <= 3 ? 48 : 32;

template <std::size_t n>
void check_split_chain(Source& src, Report& rep, const Pool<n>& pool, LineCone<Exact, n> e,
                       LineCone<Filtered, n> f, std::optional<LineCone<Double, n>> d,
                       const std::string& origin) {
  const std::string check = named<n>("split_chain");
  rep.ran(check);
  std::string history = origin;
  for (std::size_t step = 0, length = 1 + src.below(30); step < length; ++step) {
    const auto s = random_split_step<n>(src, pool);
    history += "; step " + std::to_string(step) + ": " + describe_step<n>(s);
    auto en = split_step<Exact, n>(s, e);
    auto fn = split_step<Filtered, n>(s, f);
    rep.ran(named<n>("split"));
    if (en.has_value() != fn.has_value() || (en && !(canonical(*en) == canonical(*fn))))
      return rep.fail(check, "parts differ after " + history);
    if (!en) return;  // both sides empty: the hyperplane was zero
    const bool lattice = lattice_is_cheap(*en);
    const auto re = validate(*en, lattice), rf = validate(*fn, lattice);
    if (!re.ok() || !rf.ok())
      return rep.fail(check,
                      "invalid part (" + (re.ok() ? rf.problems[0] : re.problems[0]) + ") after " + history);
    if (re.f_vector != rf.f_vector) return rep.fail(check, "f-vectors differ after " + history);
    if (lattice && f_vector(*en) != re.f_vector)
      return rep.fail(check, "the face count differs from the lattice after " + history);
    if (d) d = double_step<n>(rep, s, *d, *en);
    if (d && d->num_vertices() > 4 * kMaxChainVertices<n>) d.reset();
    if (en->num_vertices() > kMaxChainVertices<n>) return;
    e = std::move(*en);
    f = std::move(*fn);
  }
}

}  // namespace nvis::fuzz
