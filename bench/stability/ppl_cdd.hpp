#pragma once
// The anchors a user would pick instead of nvis: the Parma Polyhedra Library
// and cddlib (GMP rationals), given the same polytopes as Exact's cones
// (primitive integer vectors, so both get exact integer input).
//
// PPL keeps both representations, so its split is incremental from a known
// double description: copy the polyhedron (untimed), add_constraint(h >= 0),
// minimized_generators(); then the same with h <= 0. cddlib has no
// incremental split of a polyhedron it can copy, so its split is the double
// description of the cone's facets plus h >= 0 (and plus h <= 0) from
// scratch, the way a user would call it.
#define GMPRATIONAL
// setoper.h first (cddtypes.h uses its set_type without including it);
// clang-format would sort it after cdd.h.
// clang-format off
#include <cdd/setoper.h>
#include <cdd/cdd.h>
// clang-format on

#include <cstddef>
#include <ppl.hh>

#include "nvis/polytope/cone.hpp"

namespace nvis::bench {

namespace PPL = Parma_Polyhedra_Library;

template <std::size_t D>
PPL::Linear_Expression ppl_expr(const ExactVector<D>& v) {
  PPL::Linear_Expression e;
  for (std::size_t i = 0; i < D; ++i) e += PPL::Coefficient(v[i]) * PPL::Variable(i);
  return e;
}

// The cone as a C_Polyhedron with both representations minimized.
template <std::size_t D>
PPL::C_Polyhedron ppl_cone(const Cone<D, Exact>& c) {
  PPL::Generator_System gs;
  gs.insert(PPL::point());
  for (const auto& v : c.vertices()) gs.insert(PPL::ray(ppl_expr<D>(v)));
  PPL::C_Polyhedron p(gs);
  p.minimized_constraints();
  p.minimized_generators();
  return p;
}

// The number of rays (vertices of the projective polytope) of a minimized
// polyhedron.
inline std::size_t ppl_rays(const PPL::C_Polyhedron& p) {
  std::size_t r = 0;
  for (const auto& g : p.minimized_generators()) r += g.is_ray();
  return r;
}

// One side of a PPL split: the constraint h >= 0 (side > 0) or h <= 0.
inline void ppl_cut(PPL::C_Polyhedron& p, const PPL::Linear_Expression& h, int side) {
  if (side > 0)
    p.add_constraint(h >= 0);
  else
    p.add_constraint(h <= 0);
  p.minimized_generators();
}

inline void cdd_init() {
  static const bool done = [] {
    dd_set_global_constants();
    return true;
  }();
  (void)done;
}

// The H-representation of the cone (facets) plus the row `side` * h >= 0.
template <std::size_t D>
dd_MatrixPtr cdd_matrix(const Cone<D, Exact>& c, const ExactVector<D>& h, int side) {
  cdd_init();
  const auto rows = static_cast<dd_rowrange>(c.num_facets() + 1);
  dd_MatrixPtr m = dd_CreateMatrix(rows, static_cast<dd_colrange>(D + 1));
  m->representation = dd_Inequality;
  m->numbtype = dd_Rational;
  const auto put = [&](dd_rowrange r, const ExactVector<D>& v, int s) {
    mpq_set_si(m->matrix[r][0], 0, 1);
    for (std::size_t j = 0; j < D; ++j) {
      mpq_set_z(m->matrix[r][j + 1], v[j].get_mpz_t());
      if (s < 0) mpq_neg(m->matrix[r][j + 1], m->matrix[r][j + 1]);
    }
  };
  for (std::size_t f = 0; f < c.num_facets(); ++f) put(static_cast<dd_rowrange>(f), c.facet(f), 1);
  put(rows - 1, h, side);
  return m;
}

// The number of generators cdd finds (the origin and the extreme rays), or
// -1 on a cdd error.
inline long cdd_generators(dd_MatrixPtr m) {
  dd_ErrorType err = dd_NoError;
  dd_PolyhedraPtr p = dd_DDMatrix2Poly(m, &err);
  long count = -1;
  if (err == dd_NoError) {
    dd_MatrixPtr g = dd_CopyGenerators(p);
    count = g->rowsize;
    dd_FreeMatrix(g);
  }
  if (p) dd_FreePolyhedra(p);
  return count;
}

}  // namespace nvis::bench
