// The seed paper's Fig. 1 for a 2-D scene: left, edges A, B and the
// occluder O with sampled visible (green) and occluded (red) segments;
// right, the line-space cells of the visibility structure in the affine
// chart (u, v) = (L01, L02) / -L12 of L_2, where L = a ^ b has blades
// e0^e1, e0^e2, e1^e2 (x, y, w) and -L12 = b_y - a_y > 0 on every line from A
// to B: the visible cells (P_AB) green, the occluded cell (P_AOB) red, and
// the sampled lines as dots. Writes SVG to stdout. Run by scripts/fig1.sh.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "nvis/kernels/kernels.hpp"
#include "nvis/visibility/tree/cells.hpp"
#include "nvis/visibility/tree/locate.hpp"
#include "nvis/visibility/visibility.hpp"

using namespace nvis;
using K = Exact;

namespace {

struct P2 {
  double x, y;
};

P2 chart(const std::array<double, 3>& l) {
  return {l[0] / -l[2], l[1] / -l[2]};
}

// A convex polygon's vertices in angular order around their centroid.
std::vector<P2> ordered(std::vector<P2> p) {
  P2 c{0, 0};
  for (auto q : p) c = {c.x + q.x / p.size(), c.y + q.y / p.size()};
  std::sort(p.begin(), p.end(),
            [c](P2 a, P2 b) { return std::atan2(a.y - c.y, a.x - c.x) < std::atan2(b.y - c.y, b.x - c.x); });
  return p;
}

void polygon(const std::vector<P2>& p, const char* fill, double ox, double oy, double s) {
  std::printf("<polygon fill=\"%s\" fill-opacity=\"0.45\" stroke=\"black\" stroke-width=\"1\" points=\"",
              fill);
  for (auto q : p) std::printf("%.2f,%.2f ", ox + s * q.x, oy - s * q.y);
  std::printf("\"/>\n");
}

void segment(P2 a, P2 b, const char* colour, double width, double ox, double oy, double s) {
  std::printf("<line x1=\"%.2f\" y1=\"%.2f\" x2=\"%.2f\" y2=\"%.2f\" stroke=\"%s\" stroke-width=\"%.1f\"/>\n",
              ox + s * a.x, oy - s * a.y, ox + s * b.x, oy - s * b.y, colour, width);
}

void text(double x, double y, const char* t) {
  std::printf("<text x=\"%.1f\" y=\"%.1f\" font-family=\"sans-serif\" font-size=\"16\">%s</text>\n", x, y, t);
}

}  // namespace

int main() {
  const std::vector<Point<2>> A = {{0, 0}, {4, 0}}, B = {{1, 4}, {5, 4}}, O = {{1.5, 2}, {3, 2}};
  const auto s = build_visibility<K, 2>(A, B, {O});
  std::printf(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"900\" height=\"420\" viewBox=\"0 0 900 420\">\n");
  std::printf("<rect width=\"900\" height=\"420\" fill=\"white\"/>\n");
  // Left: the scene, scale 70 px per unit, origin at (40, 360).
  const double lx = 40, ly = 360, ls = 70;
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<std::pair<P2, bool>> dots;
  for (int i = 0; i < 14; ++i) {
    const Point<2> a{4 * u(rng), 0}, b{1 + 4 * u(rng), 4};
    const auto l = line_vec<K, 2>(homogeneous<2>(a), homogeneous<2>(b));
    const auto label = locate(s, l);
    if (!label) continue;
    const bool vis = *label == Label::Visible;
    segment({a[0], a[1]}, {b[0], b[1]}, vis ? "#2a9d4a" : "#d62828", 1.2, lx, ly, ls);
    dots.push_back({chart(K::approx(l)), vis});
  }
  segment({A[0][0], A[0][1]}, {A[1][0], A[1][1]}, "black", 4, lx, ly, ls);
  segment({B[0][0], B[0][1]}, {B[1][0], B[1][1]}, "black", 4, lx, ly, ls);
  segment({O[0][0], O[0][1]}, {O[1][0], O[1][1]}, "#555", 4, lx, ly, ls);
  text(lx + ls * 2, ly + 25, "A");
  text(lx + ls * 3, ly - ls * 4 - 10, "B");
  text(lx + ls * 3.1, ly - ls * 2 + 5, "O");
  text(20, 24, "(a) scene in G2: visible (green) and occluded (red) segments");
  // Right: the cells in the chart (u, v); here u = a_x in [0, 4] and
  // v = (a_x - b_x) / 4 in [-1.25, 0.75].
  const double rx = 470, ry = 250, rs = 95;
  segment({-0.1, 0}, {4.2, 0}, "#999", 0.8, rx, ry, rs);
  segment({0, -1.35}, {0, 0.85}, "#999", 0.8, rx, ry, rs);
  text(rx + rs * 4.22, ry + 5, "u");
  text(rx - 14, ry - rs * 0.85, "v");
  for (std::size_t p = 0; p < s.roots.size(); ++p)
    for_each_leaf(s, p, [&](std::uint32_t id, const LineCone<K, 2>& c) {
      std::vector<P2> poly;
      for (const auto& v : c.vertices()) poly.push_back(chart(K::approx(v)));
      polygon(ordered(poly), s.nodes[id].label == Label::Visible ? "#2a9d4a" : "#d62828", rx, ry, rs);
    });
  for (const auto& [q, vis] : dots)
    std::printf("<circle cx=\"%.2f\" cy=\"%.2f\" r=\"3\" fill=\"%s\" stroke=\"black\"/>\n", rx + rs * q.x,
                ry - rs * q.y, vis ? "#2a9d4a" : "#d62828");
  text(460, 24, "(b) cells of L2 in the chart (L01, L02) / -L12:");
  text(460, 44, "P_AB (visible, green), P_AOB (occluded, red)");
  std::printf("</svg>\n");
}
