#pragma once
// Theorem 3: stabs on lines built to hit the cases that matter. With the
// face's points exact on the grid the answer is known: a line through a
// point of the relative interior (all weights positive) is interior, through
// a vertex boundary, through a point outside (2v - c for a vertex v and an
// interior point c) a miss, unless both points are in the hyperplane
// (in_plane). Filtered must equal Exact everywhere, stabs(p, q) must equal
// stabs(q, p), and near-degenerate lines (nudged by 2^-1 .. 2^-60) and
// p = q (an error with its rule) are compared as well.
#include <cstddef>
#include <exception>
#include <optional>
#include <string>

#include "nvis/geometry/stabs.hpp"
#include "nvis_fuzz/check_faces.hpp"

namespace nvis::fuzz {

template <std::size_t n>
std::optional<Stab> stab_outcome_or_rule(const Point<n>& p, const Point<n>& q, const Face<n>& f, auto k,
                                         std::string& rule) {
  using K = typename decltype(k)::type;
  try {
    return stabs<K, n>(p, q, f);
  } catch (const Error& e) {
    rule = e.rule();
  } catch (const std::exception& e) {
    rule = std::string("unexpected: ") + e.what();
  }
  return std::nullopt;
}

// Compare stabs of Filtered and Double with Exact on one line; returns
// Exact's answer.
template <std::size_t n>
std::optional<Stab> compare_stabs(Report& rep, const Face<n>& f, const Point<n>& p, const Point<n>& q,
                                  const std::string& face_desc) {
  const std::string check = named<n>("stabs");
  rep.ran(check);
  std::string re, rf, rd;
  const auto e = stab_outcome_or_rule<n>(p, q, f, KernelTag<Exact>{}, re);
  const auto fi = stab_outcome_or_rule<n>(p, q, f, KernelTag<Filtered>{}, rf);
  const auto d = stab_outcome_or_rule<n>(p, q, f, KernelTag<Double>{}, rd);
  const auto str = [](const std::optional<Stab>& s, const std::string& r) {
    return s ? std::string(to_string(*s)) : "error " + r;
  };
  if (e != fi || re != rf || re.starts_with("unexpected"))
    rep.fail(check, "filtered " + str(fi, rf) + ", exact " + str(e, re) + " for the line " + hex(p) + hex(q) +
                        " and the face " + face_desc);
  if (d != e || rd != re) rep.double_disagrees(check);
  return e;
}

template <std::size_t n>
GridPoint<n> relative_interior_point(const FaceInput<n>& in, bool& exact) {
  GridPoint<n> c = in.grid[0];
  for (std::size_t i = 1; i < in.grid.size(); ++i) c = affine<n, 2>({c, in.grid[i]}, {1, 1}, 1, exact);
  return c;
}

template <std::size_t n>
std::size_t index_of(const FaceInput<n>& in, const Point<n>& v) {
  for (std::size_t i = 0; i < in.pts.size(); ++i)
    if (in.pts[i] == v) return i;
  return 0;
}

enum class Through { Interior, Vertex, Outside, Other };

template <std::size_t n>
void check_one_line(Source& src, Report& rep, const Pool<n>& pool, const FaceInput<n>& in, const Face<n>& face) {
  bool exact = in.exact && pool.exact;
  const GridPoint<n> c = relative_interior_point<n>(in, exact);
  const GridPoint<n> v = in.grid[index_of<n>(in, face.vertices[src.below(face.vertices.size())])];
  GridPoint<n> p;
  Through kind = static_cast<Through>(src.below(5) % 4);
  if (kind == Through::Interior) p = c;
  if (kind == Through::Vertex) p = v;
  if (kind == Through::Outside) p = affine<n, 2>({v, c}, {2, -1}, 0, exact);
  if (kind == Through::Other) p = src.chance(2) ? nudged<n>(src, c, exact) : pool.grid[src.below(pool.grid.size())];
  GridPoint<n> q = pool.grid[src.below(pool.grid.size())];
  if (src.chance(2)) {
    q = p;
    q.num[src.below(n)] += src.chance(2) ? 1 : -1;
  }
  if (src.chance(16)) q = p;  // the error path: p = q
  const Point<n> pp = to_point<n>(pool.frame, p, exact), qq = to_point<n>(pool.frame, q, exact);
  const std::string desc = hex(in.pts);
  const auto e = compare_stabs<n>(rep, face, pp, qq, desc);
  if (src.chance(4) && e != compare_stabs<n>(rep, face, qq, pp, desc))
    rep.fail(named<n>("stabs_symmetric"), "stabs(p, q) != stabs(q, p) for " + hex(pp) + hex(qq) + " and " + desc);
  if (!exact || !e || kind == Through::Other) return;
  const bool in_plane = in_hyperplane<Exact, n>(face, homogeneous<n>(qq));
  static constexpr Stab kExpected[] = {Stab::Interior, Stab::Boundary, Stab::Miss};
  const Stab want = in_plane ? Stab::InPlane : kExpected[static_cast<int>(kind)];
  rep.ran(named<n>("stabs_known"));
  if (*e != want)
    rep.fail(named<n>("stabs_known"), "exact stabs says " + std::string(to_string(*e)) + ", expected " +
                                          std::string(to_string(want)) + " for " + hex(pp) + hex(qq) + " and " + desc);
}

template <std::size_t n>
void check_stabs(Source& src, Report& rep, const Pool<n>& pool, const FaceInput<n>& in, const Face<n>& face) {
  for (std::size_t i = 0, lines = 1 + src.below(6); i < lines; ++i) check_one_line<n>(src, rep, pool, in, face);
}

}  // namespace nvis::fuzz
