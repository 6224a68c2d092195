#pragma once
// The Parma Polyhedra Library (PPL, GMP integers) as an independent
// reference for nvis's polytopes: the minimal polytope of two faces
// (Theorem 4, with the cut configurations of Sect. 4.3.5), Cone::hull and
// split. What nvis computes is rebuilt here from the input doubles alone:
// each double converted exactly to a rational, every vector scaled by a
// positive integer (the lcm of its denominators, a power of two) to PPL's
// integer coefficients, lines a ^ b written out coordinate by coordinate,
// a face cut along a hyperplane by its points and the crossings of every
// segment between two of them, and every cone handed to PPL, whose double
// description gives rays and facets. An nvis cone is then compared with
// PPL's ray for ray and facet for facet (primitive integer vectors, so
// equal means equal up to a positive factor), and optionally incidence for
// incidence. Link ppl gmpxx gmp.
#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <ppl.hh>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "nvis/polytope/cone.hpp"
#include "nvis/testing/rational.hpp"

namespace nvis::oracle {

namespace PPL = Parma_Polyhedra_Library;

// The homogeneous point (x, 1).
inline RatVec homogeneous(const RatVec& x) {
  RatVec h = x;
  h.emplace_back(1);
  return h;
}

// The line a ^ b through homogeneous points, in the lexicographic order of
// the index pairs (e01, e02, ..., e12, ...), coordinate n homogeneous.
inline RatVec join(const RatVec& a, const RatVec& b) {
  RatVec out;
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t j = i + 1; j < a.size(); ++j) out.push_back(a[i] * b[j] - a[j] * b[i]);
  return out;
}

// The covector c with c . (x, 1) = 0 on the affine hull of the points, or
// nothing when they do not span a hyperplane of the n-space.
inline std::optional<RatVec> hyperplane(const std::vector<RatVec>& pts) {
  const std::size_t n = pts.front().size();
  RatMatrix m;
  for (const auto& p : pts) m.push_back(homogeneous(p));
  auto k = kernel(m, n + 1);
  if (k.size() != 1) return std::nullopt;
  return k.front();
}

inline int side(const RatVec& h, const RatVec& x) {
  return sgn(dot(h, homogeneous(x)));
}

inline PPL::Linear_Expression expr(const IntVec& v) {
  PPL::Linear_Expression e;
  for (std::size_t i = 0; i < v.size(); ++i) e += PPL::Coefficient(v[i]) * PPL::Variable(i);
  return e;
}

// The vertices of conv(pts), by PPL in the n-space: the crossings of all
// segments, not only of edges, include points inside a cut part, and each
// redundant point would add lines a ^ b to the cone's double description.
inline std::vector<RatVec> extreme_points(const std::vector<RatVec>& pts) {
  const std::size_t n = pts.front().size();
  PPL::C_Polyhedron p(n, PPL::EMPTY);
  for (const auto& x : pts) {
    mpz_class den = 1;
    for (const auto& c : x) mpz_lcm(den.get_mpz_t(), den.get_mpz_t(), c.get_den_mpz_t());
    IntVec num;
    for (const auto& c : x) num.push_back(c.get_num() * (den / c.get_den()));
    p.add_generator(PPL::point(expr(num), PPL::Coefficient(den)));
  }
  std::vector<RatVec> out;
  for (const auto& g : p.minimized_generators()) {
    RatVec x;
    for (std::size_t i = 0; i < n; ++i)
      x.push_back(Rat(mpz_class(g.coefficient(PPL::Variable(i))), mpz_class(g.divisor())));
    for (auto& c : x) c.canonicalize();
    out.push_back(std::move(x));
  }
  return out;
}

// The closed part of conv(pts) where s * h . (x, 1) >= 0, by its vertices:
// among the points on that side and the points where h crosses the segment
// between each point strictly on it and each point strictly on the other.
inline std::vector<RatVec> closed_side(const std::vector<RatVec>& pts, const RatVec& h, int s) {
  std::vector<RatVec> out;
  for (const auto& p : pts)
    if (s * side(h, p) >= 0) out.push_back(p);
  for (const auto& p : pts)
    for (const auto& q : pts) {
      if (s * side(h, p) <= 0 || s * side(h, q) >= 0) continue;
      const Rat hp = dot(h, homogeneous(p)), hq = dot(h, homogeneous(q));
      out.push_back(lerp(p, q, hp / (hp - hq)));
    }
  return extreme_points(out);
}

struct ReferencePairs {
  // "regular", "boundary", "interior" (Sect. 4.3.4-4.3.5) or "coplanar".
  std::string configuration;
  // Per regular/boundary pair of parts: the nonzero lines a ^ b, as
  // primitive integer vectors.
  std::vector<std::vector<IntVec>> generators;
};

// Which sides of h the points occupy: {negative, zero, positive}.
inline std::array<bool, 3> occupied(const std::vector<RatVec>& pts, const RatVec& h) {
  std::array<bool, 3> o{false, false, false};
  for (const auto& p : pts) o[static_cast<std::size_t>(side(h, p) + 1)] = true;
  return o;
}

// Theorem 4 and Sect. 4.3.5 for two faces given by their points (both
// spanning hyperplanes): the configuration, and the generators of each pair
// of parts after cutting a face that the other's hyperplane cuts inside.
inline ReferencePairs reference_pairs(const std::vector<RatVec>& a, const std::vector<RatVec>& b) {
  const RatVec ha = *hyperplane(a), hb = *hyperplane(b);
  const auto b_on_a = occupied(b, ha), a_on_b = occupied(a, hb);
  ReferencePairs out;
  if (!b_on_a[0] && !b_on_a[2]) return {"coplanar", {}};
  const bool cut_a = a_on_b[0] && a_on_b[2], cut_b = b_on_a[0] && b_on_a[2];
  out.configuration = cut_a || cut_b ? "interior" : (a_on_b[1] || b_on_a[1] ? "boundary" : "regular");
  const auto parts = [](const std::vector<RatVec>& f, const RatVec& h, bool cut) {
    return cut ? std::vector<std::vector<RatVec>>{closed_side(f, h, 1), closed_side(f, h, -1)}
               : std::vector<std::vector<RatVec>>{extreme_points(f)};
  };
  for (const auto& pa : parts(a, hb, cut_a))
    for (const auto& pb : parts(b, ha, cut_b)) {
      out.generators.emplace_back();
      for (const auto& x : pa)
        for (const auto& y : pb) {
          const RatVec l = join(homogeneous(x), homogeneous(y));
          if (!is_zero(l)) out.generators.back().push_back(primitive(l));
        }
    }
  return out;
}

// The cone spanned by the generators, in R^D. Built from an empty
// polyhedron of dimension D, so that zero trailing coordinates keep it there.
inline PPL::C_Polyhedron cone_of(const std::vector<IntVec>& gens, std::size_t D) {
  PPL::C_Polyhedron p(D, PPL::EMPTY);
  PPL::Generator_System gs;
  gs.insert(PPL::point());
  for (const auto& g : gens)
    if (!is_zero(g)) gs.insert(PPL::ray(expr(g)));
  p.add_generators(gs);
  return p;
}

// p n {s * h . x >= 0}.
inline PPL::C_Polyhedron cut(const PPL::C_Polyhedron& p, const IntVec& h, int s) {
  PPL::C_Polyhedron q = p;
  const PPL::Linear_Expression e = expr(h);
  if (s > 0)
    q.add_constraint(e >= 0);
  else
    q.add_constraint(e <= 0);
  return q;
}

// PPL's double description of a cone: its extreme rays and inward facet
// normals (primitive), its lines and equalities, its dimension.
struct ConeData {
  std::size_t dimension = 0, lines = 0, equalities = 0, affine = 0;
  std::vector<IntVec> rays, facets, line_vectors;
};

template <class Row>
IntVec coefficients(const Row& r, std::size_t D) {
  IntVec v(D);
  for (std::size_t i = 0; i < D; ++i) v[i] = r.coefficient(PPL::Variable(i));
  return v;
}

inline ConeData cone_data(const PPL::C_Polyhedron& p) {
  ConeData d;
  d.dimension = p.space_dimension();
  d.affine = p.affine_dimension();
  for (const auto& g : p.minimized_generators()) {
    if (g.is_line()) d.line_vectors.push_back(primitive(coefficients(g, d.dimension)));
    if (g.is_ray()) d.rays.push_back(primitive(coefficients(g, d.dimension)));
  }
  d.lines = d.line_vectors.size();
  for (const auto& c : p.minimized_constraints()) {
    const IntVec v = coefficients(c, d.dimension);
    if (is_zero(v)) continue;  // the positivity constraint, if shown
    if (c.is_equality()) ++d.equalities;
    if (c.is_inequality()) d.facets.push_back(primitive(v));
  }
  return d;
}

template <std::size_t D>
IntVec int_vec(const std::array<mpz_class, D>& v) {
  return primitive(IntVec(v.begin(), v.end()));
}

// Index of each of `have` in `ref` (as primitive vectors), or the reason
// they are not the same set.
inline std::string match(const std::vector<IntVec>& have, const std::vector<IntVec>& ref, const char* what,
                         std::vector<std::size_t>& index) {
  if (have.size() != ref.size())
    return std::to_string(have.size()) + " " + what + ", PPL " + std::to_string(ref.size());
  std::map<IntVec, std::size_t> at;
  for (std::size_t i = 0; i < ref.size(); ++i) at.emplace(ref[i], i);
  std::vector<bool> seen(ref.size(), false);
  index.clear();
  for (std::size_t i = 0; i < have.size(); ++i) {
    const auto it = at.find(have[i]);
    if (it == at.end()) return std::string(what) + " " + std::to_string(i) + " is not one of PPL's";
    if (seen[it->second]) return std::string(what) + " " + std::to_string(i) + " repeats another";
    seen[it->second] = true;
    index.push_back(it->second);
  }
  return "";
}

// Residues modulo the prime 2^61 - 1: a product that is not zero modulo p
// is not zero, which settles most vertex-facet pairs of a big cone without
// a product of big integers (an exact filter, not a tolerance).
constexpr std::uint64_t kPrime = (std::uint64_t{1} << 61) - 1;

inline std::vector<std::uint64_t> residues(const IntVec& v) {
  std::vector<std::uint64_t> r;
  for (const auto& x : v) r.push_back(mpz_fdiv_ui(x.get_mpz_t(), kPrime));
  return r;
}

// Residues below 2^61 make products below 2^122: a sum of up to 64 of them
// fits in 128 bits, so one reduction at the end suffices (D <= 15).
inline bool zero_mod_p(const std::vector<std::uint64_t>& a, const std::vector<std::uint64_t>& b) {
  unsigned __int128 s = 0;
  for (std::size_t i = 0; i < a.size(); ++i) s += static_cast<unsigned __int128>(a[i]) * b[i];
  return s % kPrime == 0;
}

inline bool on_facet(const IntVec& ray, const std::vector<std::uint64_t>& ray_mod, const IntVec& facet,
                     const std::vector<std::uint64_t>& facet_mod) {
  return zero_mod_p(ray_mod, facet_mod) && dot(ray, facet) == 0;
}

// "" when the nvis cone has PPL's rays and facets (and, when asked, PPL's
// vertex-facet incidences: a ray on a facet iff their product is zero),
// else what differs.
template <std::size_t D, class K>
std::string compare_cone(const Cone<D, K>& c, const ConeData& ref, bool incidences) {
  if (ref.affine != D || ref.lines != 0) return "PPL's cone is not pointed and full-dimensional";
  std::vector<IntVec> vs, fs;
  for (const auto& v : c.vertices()) vs.push_back(int_vec<D>(K::exact(v)));
  for (const auto& f : c.facets()) fs.push_back(int_vec<D>(K::exact(f)));
  std::vector<std::size_t> vi, fi;
  std::string why = match(vs, ref.rays, "vertices", vi);
  if (why.empty()) why = match(fs, ref.facets, "facets", fi);
  if (!why.empty() || !incidences) return why;
  std::vector<std::vector<std::uint64_t>> vm, fm;
  for (std::size_t v : vi) vm.push_back(residues(ref.rays[v]));
  for (std::size_t f : fi) fm.push_back(residues(ref.facets[f]));
  for (std::size_t v = 0; v < vs.size(); ++v)
    for (std::size_t f = 0; f < fs.size(); ++f)
      if (c.incident(v, f) != on_facet(ref.rays[vi[v]], vm[v], ref.facets[fi[f]], fm[f]))
        return "vertex " + std::to_string(v) + " and facet " + std::to_string(f) + ": incidence differs";
  return "";
}

template <std::size_t D, class K>
PPL::C_Polyhedron ppl_of(const Cone<D, K>& c) {
  std::vector<IntVec> vs;
  for (const auto& v : c.vertices()) vs.push_back(int_vec<D>(K::exact(v)));
  return cone_of(vs, D);
}

// Is some facet of `a` a hyperplane with all of `b` on its other closed
// side (so that their interiors are disjoint)?
inline bool separated(const ConeData& a, const ConeData& b) {
  for (const auto& f : a.facets) {
    bool all = true;
    for (const auto& r : b.rays) all = all && sgn(dot(f, r)) <= 0;
    if (all) return true;
  }
  return false;
}

// The rays of the cone that lie on the hyperplane, sorted.
inline std::vector<IntVec> rays_on(const ConeData& c, const IntVec& h) {
  std::vector<IntVec> out;
  for (const auto& r : c.rays)
    if (dot(h, r) == 0) out.push_back(r);
  std::sort(out.begin(), out.end());
  return out;
}

inline bool holds_on(const ConeData& c, const IntVec& h) {
  for (const auto& r : c.rays)
    if (sgn(dot(h, r)) < 0) return false;
  for (const auto& l : c.line_vectors)
    if (dot(h, l) != 0) return false;
  return true;
}

inline IntVec negated(IntVec v) {
  for (auto& x : v) x = -x;
  return v;
}

// Do the parts, inside the cone `whole` with pairwise disjoint interiors,
// cover it? Sufficient, and exact for parts meeting face to face: every
// facet of a part either bounds the whole cone, or is a facet of another
// part on its other side (the same hyperplane reversed, the same rays). Were
// a point of the whole cone's interior left out, a generic segment to it
// from inside a part would leave the union through the relative interior of
// a facet, which is then neither.
inline std::string covers(const std::vector<ConeData>& parts, const ConeData& whole) {
  for (std::size_t i = 0; i < parts.size(); ++i)
    for (const auto& f : parts[i].facets) {
      if (holds_on(whole, f)) continue;
      const IntVec g = negated(f);
      const auto on = rays_on(parts[i], f);
      bool matched = false;
      for (std::size_t k = 0; k < parts.size() && !matched; ++k) {
        if (k == i) continue;
        for (const auto& h : parts[k].facets) matched = matched || (h == g && rays_on(parts[k], g) == on);
      }
      if (!matched)
        return "a facet of part " + std::to_string(i) + " inside PPL's cone has no part beyond it";
    }
  return "";
}

// "" when the pointed cones cover the reference cone (which need not be
// pointed), with disjoint interiors, each equal to PPL's hull of its own
// vertices.
template <std::size_t D, class K>
std::string compare_pieces(const std::vector<Cone<D, K>>& pieces, const ConeData& whole, bool incidences) {
  std::vector<PPL::C_Polyhedron> ps;
  std::vector<ConeData> data;
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    ps.push_back(ppl_of<D, K>(pieces[i]));
    data.push_back(cone_data(ps.back()));
    const std::string why = compare_cone<D, K>(pieces[i], data.back(), incidences);
    if (!why.empty()) return "part " + std::to_string(i) + ": " + why;
    for (const auto& f : whole.facets)
      if (!holds_on(data.back(), f)) return "part " + std::to_string(i) + " leaves PPL's cone";
  }
  for (std::size_t i = 0; i < ps.size(); ++i)
    for (std::size_t j = i + 1; j < ps.size(); ++j) {
      if (separated(data[i], data[j])) continue;
      PPL::C_Polyhedron meet = ps[i];
      meet.intersection_assign(ps[j]);
      if (meet.affine_dimension() == D)
        return "parts " + std::to_string(i) + " and " + std::to_string(j) + " overlap";
    }
  return covers(data, whole);
}

// The f-vector of a pointed full-dimensional cone from PPL's rays and
// facets alone (vertices first, facets last): its faces are the nonempty
// intersections of the facets' ray sets, each of dimension rank - 1 of its
// rays (exact rationals). Every face is met by intersecting a larger one
// with a facet, starting from the whole cone.
inline std::vector<std::size_t> f_vector(const ConeData& c) {
  using RaySet = std::vector<bool>;
  std::vector<RaySet> on;
  for (const auto& f : c.facets) {
    RaySet s(c.rays.size());
    for (std::size_t r = 0; r < c.rays.size(); ++r) s[r] = dot(f, c.rays[r]) == 0;
    on.push_back(std::move(s));
  }
  std::set<RaySet> faces;
  std::vector<RaySet> unexpanded{RaySet(c.rays.size(), true)};
  while (!unexpanded.empty()) {
    const RaySet face = std::move(unexpanded.back());
    unexpanded.pop_back();
    for (const auto& s : on) {
      RaySet meet(face.size());
      bool any = false;
      for (std::size_t r = 0; r < face.size(); ++r) any = (meet[r] = face[r] && s[r]) || any;
      if (any && faces.insert(meet).second) unexpanded.push_back(std::move(meet));
    }
  }
  std::vector<std::size_t> out(c.dimension - 1, 0);
  for (const auto& face : faces) {
    RatMatrix m;
    for (std::size_t r = 0; r < face.size(); ++r)
      if (face[r]) m.emplace_back(c.rays[r].begin(), c.rays[r].end());
    const std::size_t k = rank(m, c.dimension);
    if (k >= 1 && k < c.dimension) ++out[k - 1];
  }
  return out;
}

}  // namespace nvis::oracle
