#pragma once
// Polytopes of line space in one include: cones and their hulls, the
// minimal polytope of a face pair (Theorem 4, Sect. 4.3.5), the split of a
// polytope by a hyperplane, and the face lattice.
#include "nvis/polytope/cone.hpp"
#include "nvis/polytope/face_pair.hpp"
#include "nvis/polytope/hull.hpp"
#include "nvis/polytope/lattice.hpp"
#include "nvis/polytope/minimal_polytope.hpp"
#include "nvis/polytope/split.hpp"
