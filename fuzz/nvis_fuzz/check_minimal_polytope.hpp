#pragma once
// The minimal polytope (Theorem 4) of face pairs aimed at every configuration
// and its degenerate edges (gen_face_pairs.hpp): Filtered must give Exact's
// configuration and the same cones (canonical.hpp), or the same error rule;
// every cone must pass the validator (with the face lattice, Euler-Poincare
// and the diamond property, when small enough to derive), with equal
// f-vectors, the face count's (lattice.hpp) among them; and, as Definition
// 3 demands, every line a ^ b from a point of A to a point of B (vertices,
// and exact relative-interior points) lies in one of Exact's cones. Double
// is counted when it differs, throws or yields an invalid cone (when asked
// for: Double can loop here, see docs/fuzzing.md).
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "nvis/polytope/minimal_polytope.hpp"
#include "nvis/testing/validate.hpp"
#include "nvis_fuzz/canonical.hpp"
#include "nvis_fuzz/check_faces.hpp"
#include "nvis_fuzz/check_stabs.hpp"
#include "nvis_fuzz/gen_face_pairs.hpp"

namespace nvis::fuzz {

template <class K, std::size_t n>
struct PolytopeOutcome {
  std::optional<MinimalPolytope<K, n>> mp;
  std::string rule;
};

template <class K, std::size_t n>
PolytopeOutcome<K, n> build_minimal_polytope(const Face<n>& a, const Face<n>& b) {
  try {
    return {minimal_polytope<K, n>(a, b), ""};
  } catch (const Error& e) {
    return {std::nullopt, e.rule()};
  } catch (const std::exception& e) {
    return {std::nullopt, std::string("unexpected: ") + e.what()};
  }
}

// Lattices are derived only for cones small enough that doing so is cheap:
// a 9-polytope (D = 10) of 24 vertices took fuzz_polytopes over 30 s under
// the sanitizers, so D = 10 gets a smaller bound.
template <std::size_t D, class K>
bool lattice_is_cheap(const Cone<D, K>& c) {
  if (D <= 6) return c.num_vertices() <= 24 && c.num_facets() <= 40;
  return D <= 10 && c.num_vertices() <= 14 && c.num_facets() <= 20;
}

template <std::size_t n>
std::string describe_pair(const FaceInput<n>& a, const FaceInput<n>& b) {
  return "A " + hex(a.pts) + " B " + hex(b.pts);
}

template <std::size_t n>
bool same_polytopes(const MinimalPolytope<Exact, n>& e, const MinimalPolytope<Filtered, n>& f) {
  if (e.configuration != f.configuration || e.pairs.size() != f.pairs.size()) return false;
  for (std::size_t p = 0; p < e.pairs.size(); ++p) {
    if (e.pairs[p].size() != f.pairs[p].size()) return false;
    for (std::size_t c = 0; c < e.pairs[p].size(); ++c)
      if (!(canonical(e.pairs[p][c]) == canonical(f.pairs[p][c]))) return false;
  }
  return true;
}

template <std::size_t n>
bool same_shape(const MinimalPolytope<Exact, n>& e, const MinimalPolytope<Double, n>& d) {
  const auto ec = e.polytopes();
  const auto dc = d.polytopes();
  if (e.configuration != d.configuration || ec.size() != dc.size()) return false;
  for (std::size_t i = 0; i < ec.size(); ++i)
    if (ec[i].num_vertices() != dc[i].num_vertices() || ec[i].num_facets() != dc[i].num_facets())
      return false;
  return true;
}

template <std::size_t n>
void validate_cones(Report& rep, const std::string& check, const MinimalPolytope<Exact, n>& e,
                    const MinimalPolytope<Filtered, n>& f, const std::string& desc) {
  const auto ec = e.polytopes();
  const auto fc = f.polytopes();
  for (std::size_t i = 0; i < ec.size(); ++i) {
    const bool lattice = lattice_is_cheap(ec[i]);
    const auto re = validate(ec[i], lattice), rf = validate(fc[i], lattice);
    if (!re.ok())
      rep.fail(check, "exact cone " + std::to_string(i) + " invalid (" + re.problems[0] + ") on " + desc);
    if (!rf.ok())
      rep.fail(check, "filtered cone " + std::to_string(i) + " invalid (" + rf.problems[0] + ") on " + desc);
    if (re.f_vector != rf.f_vector) rep.fail(check, "f-vectors differ on " + desc);
    if (lattice && f_vector(ec[i]) != re.f_vector)
      rep.fail(check, "the face count differs from the lattice on " + desc);
    if (lattice) rep.ran(named<n>("f_vector"));
  }
}

template <std::size_t n>
bool in_some_cone(const std::vector<LineCone<Exact, n>>& cones, const Point<n>& a, const Point<n>& b) {
  const auto l = line_vec<Exact, n>(homogeneous<n>(a), homogeneous<n>(b));
  for (const auto& c : cones)
    if (c.contains(l)) return true;
  return false;
}

// Definition 3, property 1, on vertex pairs and exact interior points.
template <std::size_t n>
void check_property1(Source& src, Report& rep, const Pool<n>& pool, const FaceInput<n>& ia, const Face<n>& a,
                     const FaceInput<n>& ib, const Face<n>& b, const MinimalPolytope<Exact, n>& e) {
  bool exact = ia.exact && ib.exact;
  const auto ca = to_point<n>(pool.frame, relative_interior_point<n>(ia, exact), exact);
  const auto cb = to_point<n>(pool.frame, relative_interior_point<n>(ib, exact), exact);
  if (!exact) return;
  const auto cones = e.polytopes();
  const std::string check = named<n>("definition3");
  for (int k = 0; k < 4; ++k) {
    const Point<n> p = src.chance(3) ? ca : a.vertices[src.below(a.vertices.size())];
    const Point<n> q = src.chance(3) ? cb : b.vertices[src.below(b.vertices.size())];
    if (p == q) continue;
    rep.ran(check);
    if (!in_some_cone<n>(cones, p, q))
      rep.fail(check,
               "the line " + hex(p) + hex(q) + " from A to B is in no cone, for " + describe_pair<n>(ia, ib));
  }
}

template <std::size_t n>
void check_minimal_polytope(Source& src, Report& rep, const Pool<n>& pool,
                            std::optional<MinimalPolytope<Exact, n>>& e_out,
                            std::optional<MinimalPolytope<Filtered, n>>& f_out,
                            std::optional<MinimalPolytope<Double, n>>& d_out, bool with_double) {
  const auto [ia, ib] = random_face_pair<n>(src, pool);
  const auto fa = build_face<Exact, n>(ia.pts), fb = build_face<Exact, n>(ib.pts);
  if (!fa.face || !fb.face) return;
  const std::string check = named<n>("minimal_polytope"), desc = describe_pair<n>(ia, ib);
  rep.ran(check);
  rep.trace_input(check, desc);
  auto e = build_minimal_polytope<Exact, n>(*fa.face, *fb.face);
  auto f = build_minimal_polytope<Filtered, n>(*fa.face, *fb.face);
  PolytopeOutcome<Double, n> d;
  if (with_double) d = build_minimal_polytope<Double, n>(*fa.face, *fb.face);
  if (e.mp.has_value() != f.mp.has_value() || e.rule != f.rule || e.rule.starts_with("unexpected"))
    return rep.fail(check, "outcomes differ (exact " + (e.mp ? "ok" : e.rule) + ", filtered " +
                               (f.mp ? "ok" : f.rule) + ") on " + desc);
  if (!e.mp) {
    if (with_double && (d.mp || d.rule != e.rule)) rep.double_disagrees(check);
    return;
  }
  rep.ran(named<n>(to_string(e.mp->configuration).data()));
  if (!same_polytopes<n>(*e.mp, *f.mp)) rep.fail(check, "cones differ on " + desc);
  validate_cones<n>(rep, check, *e.mp, *f.mp, desc);
  check_property1<n>(src, rep, pool, ia, *fa.face, ib, *fb.face, *e.mp);
  if (with_double && (!d.mp || !same_shape<n>(*e.mp, *d.mp))) rep.double_disagrees(check);
  e_out = std::move(e.mp);
  f_out = std::move(f.mp);
  d_out = std::move(d.mp);
}

}  // namespace nvis::fuzz
