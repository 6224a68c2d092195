#pragma once
// An exact visibility oracle that knows nothing of nvis's line space, its
// geometry or its kernels: faces and segments in rational coordinates
// (rational.hpp), the measure-sense answer of PROTOCOL.md's `visible`.
//
// A face is its points, its hyperplane normal . x = offset and its facets
// inside that hyperplane, g . x >= g0, found by brute force: every n-1
// points spanning an (n-2)-flat with all points weakly on one side of it.
// The open segment (a, b), a in relint A and b in relint B, is
//   blocked  when some occluder O has its relative interior crossed by the
//            line of a and b, with a and b strictly on opposite sides of
//            H_O (an open condition: nearby segments are blocked too);
//   clear    when for every O the closed segment [a, b] misses O, or
//            touches it only at a while no point of O is strictly on b's
//            side of H_A (or likewise at b): again nearby segments are
//            clear, so a clear segment has an open neighbourhood of them;
//   grazing  otherwise (touching an occluder anywhere else: a set of
//            segments of measure zero, which decides nothing).
// n = 2 gets the exact answer by an angular sweep: every condition above
// changes only on the lines through a critical point (a point of a face, or
// where H_A or H_B meets an occluder's line), so the lines through no such
// point form open cells of constant verdict; one line per cell is taken,
// strictly between consecutive critical directions and then strictly
// between consecutive critical points' offsets. n >= 3 gets refutations:
// random rational segments between A and B, of which a clear one
// contradicts `none` and a blocked one `full`. Both judge witness lines.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <random>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "nvis/testing/rational.hpp"

namespace nvis::oracle {

struct RatFace {
  std::vector<RatVec> pts;
  RatVec normal;
  Rat offset;
  std::vector<std::pair<RatVec, Rat>> facets;  // g . x >= g0 on the face
};

// The facet inequality of the (n-2)-flat through the points `s` inside
// H_F, oriented to hold on all of pts, when it supports them.
inline std::optional<std::pair<RatVec, Rat>> facet_through(const std::vector<RatVec>& s, const RatFace& f) {
  const std::size_t n = f.normal.size();
  RatMatrix m{f.normal};
  for (std::size_t k = 1; k < s.size(); ++k) m.push_back(minus(s[k], s[0]));
  const auto k = kernel(m, n);
  if (k.size() != 1) return std::nullopt;  // the points span less than an (n-2)-flat
  RatVec g = k[0];
  Rat g0 = dot(g, s[0]);
  bool pos = false, neg = false;
  for (const auto& p : f.pts) {
    const int t = sgn(dot(g, p) - g0);
    pos = pos || t > 0;
    neg = neg || t < 0;
  }
  if (pos == neg) return std::nullopt;  // cuts the face (both cannot be false)
  if (neg) {
    for (auto& x : g) x = -x;
    g0 = -g0;
  }
  return std::pair<RatVec, Rat>{g, g0};
}

// Calls f on every k-subset of 0..m-1.
template <class F>
void for_each_subset(std::size_t m, std::size_t k, F&& f) {
  std::vector<std::size_t> idx(k);
  for (std::size_t i = 0; i < k; ++i) idx[i] = i;
  while (k <= m) {
    f(idx);
    std::size_t i = k;
    while (i > 0 && idx[i - 1] == m - k + i - 1) --i;
    if (i == 0) return;
    ++idx[i - 1];
    for (std::size_t j = i; j < k; ++j) idx[j] = idx[j - 1] + 1;
  }
}

// The face of the points, or nothing when they span no hyperplane.
inline std::optional<RatFace> make_rat_face(const std::vector<RatVec>& pts) {
  const std::size_t n = pts.front().size();
  RatMatrix m;
  for (const auto& p : pts) {
    m.push_back(p);
    m.back().emplace_back(1);
  }
  const auto k = kernel(m, n + 1);
  if (k.size() != 1) return std::nullopt;
  RatFace f{pts, RatVec(k[0].begin(), k[0].begin() + static_cast<std::ptrdiff_t>(n)), -k[0][n], {}};
  std::set<IntVec> seen;
  for_each_subset(pts.size(), n - 1, [&](const std::vector<std::size_t>& idx) {
    std::vector<RatVec> s;
    for (std::size_t i : idx) s.push_back(pts[i]);
    auto facet = facet_through(s, f);
    if (!facet) return;
    RatVec key = facet->first;
    key.push_back(facet->second);
    if (seen.insert(primitive(key)).second) f.facets.push_back(std::move(*facet));
  });
  return f;
}

inline int side(const RatFace& f, const RatVec& x) {
  return sgn(dot(f.normal, x) - f.offset);
}

enum class Hit { Miss, Boundary, Interior, InPlane };

// Where x, a point of H_F, lies in the face.
inline Hit where(const RatFace& f, const RatVec& x) {
  Hit h = Hit::Interior;
  for (const auto& [g, g0] : f.facets) {
    const int t = sgn(dot(g, x) - g0);
    if (t < 0) return Hit::Miss;
    if (t == 0) h = Hit::Boundary;
  }
  return h;
}

// The point where the line pq meets H_F (pq not parallel to it).
inline RatVec meet(const RatVec& p, const RatVec& q, const RatFace& f) {
  const Rat t = (f.offset - dot(f.normal, p)) / dot(f.normal, minus(q, p));
  return lerp(p, q, t);
}

inline Hit stab(const RatVec& p, const RatVec& q, const RatFace& f) {
  if (dot(f.normal, minus(q, p)) == 0) return side(f, p) == 0 ? Hit::InPlane : Hit::Miss;
  return where(f, meet(p, q, f));
}

enum class Verdict { Clear, Blocked, Grazing, NotBetween };

inline const char* to_string(Verdict v) {
  switch (v) {
    case Verdict::Clear:
      return "clear";
    case Verdict::Blocked:
      return "blocked";
    case Verdict::Grazing:
      return "grazing";
    case Verdict::NotBetween:
      return "not between A and B";
  }
  return "?";
}

struct RatScene {
  RatFace a, b;
  std::vector<RatFace> occ;
};

inline bool in_hyperplane(const RatFace& o, const RatFace& f) {
  for (const auto& p : f.pts)
    if (side(o, p) != 0) return false;
  return true;
}

// The scene of the point lists, or nothing when a face spans no hyperplane.
template <class Points>
std::optional<RatScene> make_rat_scene(const Points& a, const Points& b, const std::vector<Points>& occ) {
  const auto face = [](const Points& pts) {
    std::vector<RatVec> r;
    for (const auto& p : pts) r.push_back(to_rat(p));
    return make_rat_face(r);
  };
  auto fa = face(a), fb = face(b);
  if (!fa || !fb) return std::nullopt;
  RatScene s{std::move(*fa), std::move(*fb), {}};
  for (const auto& o : occ) {
    auto fo = face(o);
    if (!fo) return std::nullopt;
    s.occ.push_back(std::move(*fo));
  }
  return s;
}

// Does some point of the face lie strictly on side s of the hyperplane
// of f?
inline bool reaches(const RatFace& o, const RatFace& f, int s) {
  for (const auto& p : o.pts)
    if (side(f, p) == s) return true;
  return false;
}

// The parameters t in [0, 1] of the closed segment a + t (b - a) inside the
// closed face O, as an interval [lo, hi] (lo > hi: empty).
inline std::pair<Rat, Rat> contact(const RatVec& a, const RatVec& b, const RatFace& o) {
  const RatVec w = minus(b, a);
  const Rat den = dot(o.normal, w), at_a = dot(o.normal, a) - o.offset;
  Rat lo = 0, hi = 1;
  if (den != 0) {
    lo = hi = -at_a / den;  // the one point on H_O
  } else if (at_a != 0) {
    return {1, 0};  // parallel to H_O, off it
  }
  if (lo < 0 || hi > 1) return {1, 0};
  for (const auto& [g, g0] : o.facets) {  // g . (a + t w) >= g0 on O
    const Rat alpha = dot(g, a) - g0, beta = dot(g, w);
    if (beta == 0 && alpha < 0) return {1, 0};
    if (beta > 0 && -alpha / beta > lo) lo = -alpha / beta;
    if (beta < 0 && -alpha / beta < hi) hi = -alpha / beta;
  }
  return {lo, hi};
}

enum class Against { Clear, Blocked, Grazing };

// The open segment (a, b) against one occluder. Blocked: it crosses H_O
// strictly inside (0, 1) at a point of relint O. Clear when the closed
// segment misses O, or touches it only at its end a while no point of O is
// strictly on b's side of H_A (nearby segments run strictly on that side
// after leaving H_A, so they miss O too; the same at b). Touching O
// anywhere else lets nearby segments cross relint O: grazing.
inline Against against(const RatVec& a, const RatVec& b, const RatScene& s, const RatFace& o) {
  const auto [lo, hi] = contact(a, b, o);
  if (lo > hi) return Against::Clear;
  if (lo == hi && lo > 0 && lo < 1)
    return where(o, lerp(a, b, lo)) == Hit::Interior && dot(o.normal, minus(b, a)) != 0 ? Against::Blocked
                                                                                        : Against::Grazing;
  if (hi == 0) return reaches(o, s.a, side(s.a, b)) ? Against::Grazing : Against::Clear;
  if (lo == 1) return reaches(o, s.b, side(s.b, a)) ? Against::Grazing : Against::Clear;
  return Against::Grazing;
}

// The verdict of the open segment (a, b), a in relint A, b in relint B,
// a != b.
inline Verdict segment_verdict(const RatVec& a, const RatVec& b, const RatScene& s) {
  bool grazing = false;
  for (const auto& o : s.occ) {
    const Against v = against(a, b, s, o);
    if (v == Against::Blocked) return Verdict::Blocked;
    grazing = grazing || v == Against::Grazing;
  }
  return grazing ? Verdict::Grazing : Verdict::Clear;
}

// The verdict of the line through p and q: it must stab the relative
// interiors of A and B (else NotBetween), and is judged on its segment
// between them.
inline Verdict line_verdict(const RatVec& p, const RatVec& q, const RatScene& s) {
  if (stab(p, q, s.a) != Hit::Interior || stab(p, q, s.b) != Hit::Interior) return Verdict::NotBetween;
  const RatVec a = meet(p, q, s.a), b = meet(p, q, s.b);
  if (a == b) return Verdict::Grazing;  // through a point common to A and B
  return segment_verdict(a, b, s);
}

// none / partial / full from which verdicts occur on a set of positive
// measure; "undetermined" when no line is between A and B.
inline std::string answer(bool clear, bool blocked) {
  if (!clear && !blocked) return "undetermined";
  return !clear ? "none" : (!blocked ? "full" : "partial");
}

// ------------------------------------------------------------ n = 2: sweep

struct SweepResult {
  std::string visibility;
  std::size_t lines = 0, between = 0, grazing = 0;  // grazing lines are an oracle bug
};

// The critical points: every point of a face, and where the lines of A and
// of B meet each other and each occluder's line.
inline std::vector<RatVec> critical_points(const RatScene& s) {
  std::vector<RatVec> pts = s.a.pts;
  pts.insert(pts.end(), s.b.pts.begin(), s.b.pts.end());
  std::vector<const RatFace*> lines{&s.b};
  for (const auto& o : s.occ) {
    pts.insert(pts.end(), o.pts.begin(), o.pts.end());
    lines.push_back(&o);
  }
  for (const RatFace* f : {&s.a, &s.b})
    for (const RatFace* g : lines) {
      if (f == g) continue;
      const Rat det = f->normal[0] * g->normal[1] - f->normal[1] * g->normal[0];
      if (det == 0) continue;  // parallel: their point at infinity is a face's direction
      pts.push_back({(f->offset * g->normal[1] - g->offset * f->normal[1]) / det,
                     (f->normal[0] * g->offset - g->normal[0] * f->offset) / det});
    }
  return pts;
}

inline Rat cross(const RatVec& u, const RatVec& v) {
  return u[0] * v[1] - u[1] * v[0];
}

// The distinct directions of the lines through two critical points, in the
// upper half-plane, sorted by angle.
inline std::vector<RatVec> critical_directions(const std::vector<RatVec>& pts) {
  std::vector<RatVec> dirs;
  for (std::size_t i = 0; i < pts.size(); ++i)
    for (std::size_t j = i + 1; j < pts.size(); ++j) {
      RatVec d = minus(pts[j], pts[i]);
      if (is_zero(d)) continue;
      if (d[1] < 0 || (d[1] == 0 && d[0] < 0)) d = {-d[0], -d[1]};
      dirs.push_back(std::move(d));
    }
  const auto before = [](const RatVec& u, const RatVec& v) { return sgn(cross(u, v)) > 0; };
  std::sort(dirs.begin(), dirs.end(), before);
  dirs.erase(std::unique(dirs.begin(), dirs.end(),
                         [](const RatVec& u, const RatVec& v) { return cross(u, v) == 0; }),
             dirs.end());
  return dirs;
}

// One direction strictly inside each open arc between consecutive critical
// directions (of the half-turn of directions of unoriented lines).
inline std::vector<RatVec> sample_directions(const std::vector<RatVec>& dirs) {
  if (dirs.size() == 1) return {{-dirs[0][1], dirs[0][0]}};
  std::vector<RatVec> out;
  for (std::size_t i = 0; i + 1 < dirs.size(); ++i)
    out.push_back({dirs[i][0] + dirs[i + 1][0], dirs[i][1] + dirs[i + 1][1]});
  out.push_back({dirs.back()[0] - dirs[0][0], dirs.back()[1] - dirs[0][1]});
  return out;
}

inline SweepResult sweep_visibility(const RatScene& s) {
  const auto pts = critical_points(s);
  SweepResult r;
  bool clear = false, blocked = false;
  for (const RatVec& d : sample_directions(critical_directions(pts))) {
    const RatVec nrm{-d[1], d[0]};
    const Rat nn = dot(nrm, nrm);
    std::vector<Rat> offsets;
    for (const auto& p : pts) offsets.push_back(dot(nrm, p));
    std::sort(offsets.begin(), offsets.end());
    offsets.erase(std::unique(offsets.begin(), offsets.end()), offsets.end());
    for (std::size_t k = 0; k + 1 < offsets.size(); ++k) {
      const Rat c = (offsets[k] + offsets[k + 1]) / 2;
      const RatVec p{nrm[0] * c / nn, nrm[1] * c / nn}, q{p[0] + d[0], p[1] + d[1]};
      ++r.lines;
      const Verdict v = line_verdict(p, q, s);
      r.between += v != Verdict::NotBetween;
      r.grazing += v == Verdict::Grazing;
      clear = clear || v == Verdict::Clear;
      blocked = blocked || v == Verdict::Blocked;
    }
  }
  r.visibility = answer(clear, blocked);
  return r;
}

// ------------------------------------------------ n >= 3: random segments

// A random point of relint F: a combination of all its points with
// positive random weights (in the relative interior of their hull).
inline RatVec relint_point(const RatFace& f, std::mt19937_64& rng) {
  std::uniform_int_distribution<std::uint32_t> w(1, 1u << 20);
  RatVec x(f.normal.size(), Rat(0));
  Rat total = 0;
  for (const auto& p : f.pts) {
    const Rat c = w(rng);
    total += c;
    for (std::size_t i = 0; i < x.size(); ++i) x[i] += c * p[i];
  }
  for (auto& c : x) c /= total;
  return x;
}

struct Samples {
  std::size_t clear = 0, blocked = 0, grazing = 0;
};

inline Samples sample_segments(const RatScene& s, std::size_t count, std::mt19937_64& rng) {
  Samples out;
  for (std::size_t k = 0; k < count; ++k) {
    const RatVec a = relint_point(s.a, rng), b = relint_point(s.b, rng);
    const Verdict v = a == b ? Verdict::Grazing : segment_verdict(a, b, s);
    out.clear += v == Verdict::Clear;
    out.blocked += v == Verdict::Blocked;
    out.grazing += v == Verdict::Grazing;
  }
  return out;
}

// "" when the answer is consistent with the samples: no clear segment for
// `none`, no blocked one for `full`.
inline std::string refuted(const std::string& visibility, const Samples& s) {
  if (visibility == "none" && s.clear > 0) return std::to_string(s.clear) + " clear segments refute none";
  if (visibility == "full" && s.blocked > 0)
    return std::to_string(s.blocked) + " blocked segments refute full";
  return "";
}

}  // namespace nvis::oracle
