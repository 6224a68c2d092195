// The visible region of a light polygon in 3-D, seen from a few points
// (docs/visible-region-3d.svg). The light A is the square [0, 1]^2 at
// height 1, the receiver B the square [-1, 2]^2 on the floor, and three
// occluders hang between them. Left: the scene from above, with the sample
// points on B. Right: for each point p, the light square in its own (x, y)
// coordinates, with the exact visible pieces returned by visible_region
// shaded (each convex piece outlined) and, dashed, each occluder projected
// from p onto the light's plane: the visible part must be the square minus
// these shadows, which the picture lets one check by eye. Writes SVG to
// stdout. Run by scripts/visible-region-3d.sh.
#include <cstdio>
#include <string>
#include <vector>

#include "nvis/kernels/kernels.hpp"
#include "nvis/visibility/region/region.hpp"
#include "nvis/visibility/tree/build.hpp"

using namespace nvis;
using K = Filtered;

namespace {

using Poly = std::vector<Point<3>>;

// An SVG polygon of the (x, y) coordinates, drawn at (ox, oy) with s px per
// unit (y up).
void polygon(const Poly& p, const std::string& style, double ox, double oy, double s) {
  std::printf("<polygon %s points=\"", style.c_str());
  for (const auto& q : p) std::printf("%.2f,%.2f ", ox + s * q[0], oy - s * q[1]);
  std::printf("\"/>\n");
}

void text(double x, double y, const std::string& t, int size = 15) {
  std::printf("<text x=\"%.1f\" y=\"%.1f\" font-family=\"sans-serif\" font-size=\"%d\">%s</text>\n", x, y,
              size, t.c_str());
}

// The central projection from p of v onto the light's plane z = 1 (v is
// strictly below it and above p, so the ray from p through v reaches it).
Point<3> project(const Point<3>& p, const Point<3>& v) {
  const double t = (1 - p[2]) / (v[2] - p[2]);
  return {p[0] + t * (v[0] - p[0]), p[1] + t * (v[1] - p[1]), 1};
}

}  // namespace

int main() {
  const Poly A = {{0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  const Poly B = {{-1, -1, 0}, {2, -1, 0}, {2, 2, 0}, {-1, 2, 0}};
  const std::vector<Poly> O = {{{0.1, 0.2, 0.6}, {0.6, 0.1, 0.6}, {0.35, 0.55, 0.6}},
                               {{0.55, 0.45, 0.7}, {0.95, 0.45, 0.7}, {0.95, 0.85, 0.7}, {0.55, 0.85, 0.7}},
                               {{-0.4, 0.7, 0.4}, {0.3, 0.65, 0.4}, {0.2, 1.3, 0.4}}};
  const std::vector<Point<3>> points = {{0.5, 0.5, 0}, {1.3, 0.2, 0}, {-0.2, 1.4, 0}, {1.6, 1.7, 0}};
  const auto s = build_visibility<K, 3>(A, B, O);
  const RegionQuery<K, 3> q(s, true);
  const char* colours[] = {"#d62828", "#2a6fdb", "#2a9d4a", "#9b5de5"};
  std::printf(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"1160\" height=\"470\" viewBox=\"0 0 1160 470\">\n");
  std::printf("<rect width=\"1160\" height=\"470\" fill=\"white\"/>\n");
  // Left: top view, 110 px per unit, x in [-1, 2] from 30 px.
  const double lx = 30 + 110, ly = 80 + 2 * 110, ls = 110;
  text(20, 30, "(a) from above: receiver B (floor), light A (z = 1, yellow),");
  text(20, 50, "occluders (grey, z = 0.6, 0.7, 0.4) and the points p1..p4 on B");
  polygon(B, "fill=\"#f4f4f4\" stroke=\"black\"", lx, ly, ls);
  polygon(A, "fill=\"#ffe066\" stroke=\"black\"", lx, ly, ls);
  for (const auto& o : O) polygon(o, "fill=\"#555\" fill-opacity=\"0.55\" stroke=\"black\"", lx, ly, ls);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto& p = points[i];
    std::printf("<circle cx=\"%.1f\" cy=\"%.1f\" r=\"5\" fill=\"%s\"/>\n", lx + ls * p[0], ly - ls * p[1],
                colours[i]);
    text(lx + ls * p[0] + 7, ly - ls * p[1] - 6, "p" + std::to_string(i + 1));
  }
  // Right: one panel per point, the light square at 170 px per unit.
  const double ps = 170;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double ox = 420 + static_cast<double>(i % 2) * 370,
                 oy = 60 + 170 + static_cast<double>(i / 2) * 215;
    const auto r = q.query(points[i]);
    char title[160];
    std::snprintf(title, sizeof title, "(%c) A from p%zu: %zu pieces, %.1f %% seen",
                  'b' + static_cast<int>(i), i + 1, r.regions.size(), 100 * r.fraction);
    text(ox - 10, oy - ps - 10, title, 13);
    std::printf(
        "<clipPath id=\"c%zu\"><rect x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" height=\"%.1f\"/></clipPath>\n", i,
        ox, oy - ps, ps, ps);
    polygon(A, "fill=\"#333\" fill-opacity=\"0.15\" stroke=\"black\"", ox, oy, ps);
    for (const auto& piece : r.regions)
      polygon(piece, "fill=\"#ffe066\" stroke=\"#b08900\" stroke-width=\"1\"", ox, oy, ps);
    std::printf("<g clip-path=\"url(#c%zu)\">\n", i);
    for (const auto& o : O) {
      Poly shadow;
      for (const auto& v : o) shadow.push_back(project(points[i], v));
      polygon(shadow,
              std::string("fill=\"none\" stroke=\"") + colours[i] +
                  "\" stroke-width=\"1.5\" stroke-dasharray=\"5,3\"",
              ox, oy, ps);
    }
    std::printf("</g>\n");
  }
  text(420, 462,
       "yellow: the exact visible pieces (visible_region); dashed: occluders projected from the point", 13);
  std::printf("</svg>\n");
}
