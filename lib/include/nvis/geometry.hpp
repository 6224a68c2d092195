#pragma once
// Points, flats, faces and lines of n-space in one include: orientation of a
// line against an (n-2)-flat (Theorem 2) and stabbing of a face (Theorem 3).
#include "nvis/geometry/face.hpp"
#include "nvis/geometry/flat.hpp"
#include "nvis/geometry/line_space.hpp"
#include "nvis/geometry/orientation.hpp"
#include "nvis/geometry/point.hpp"
#include "nvis/geometry/segment.hpp"
#include "nvis/geometry/stabs.hpp"
