// Writes the default scene's mesh (scenes/default/lattice.obj): a roof
// lattice of nodes and beams on 121 columns over a tiled ground, about
// 5,000 convex quads and polygons, all exactly planar (axis-aligned faces
// and vertical column sides whose top and bottom corners share x and z).
// The roof shadows the columns and the ground; the columns shadow each
// other. Deterministic: the same file every time.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <numbers>
#include <string>
#include <vector>

namespace {

using P = std::array<double, 3>;

struct Obj {
  std::vector<P> vertices;
  std::vector<std::vector<std::size_t>> faces;
  void face(const std::vector<P>& ps) {
    std::vector<std::size_t> f;
    for (const auto& p : ps) {
      vertices.push_back(p);
      f.push_back(vertices.size());
    }
    faces.push_back(f);
  }
};

// An axis-aligned box without the faces listed in `skip` ("-x", "+y", ...),
// each face wound counter-clockwise seen from outside.
void box(Obj& o, P lo, P hi, const std::string& skip = "") {
  const double x0 = lo[0], y0 = lo[1], z0 = lo[2], x1 = hi[0], y1 = hi[1], z1 = hi[2];
  auto keep = [&](const char* f) { return skip.find(f) == std::string::npos; };
  if (keep("-x")) o.face({{x0, y0, z0}, {x0, y0, z1}, {x0, y1, z1}, {x0, y1, z0}});
  if (keep("+x")) o.face({{x1, y0, z0}, {x1, y1, z0}, {x1, y1, z1}, {x1, y0, z1}});
  if (keep("-y")) o.face({{x0, y0, z0}, {x1, y0, z0}, {x1, y0, z1}, {x0, y0, z1}});
  if (keep("+y")) o.face({{x0, y1, z0}, {x0, y1, z1}, {x1, y1, z1}, {x1, y1, z0}});
  if (keep("-z")) o.face({{x0, y0, z0}, {x0, y1, z0}, {x1, y1, z0}, {x1, y0, z0}});
  if (keep("+z")) o.face({{x0, y0, z1}, {x1, y0, z1}, {x1, y1, z1}, {x0, y1, z1}});
}

// The side of a vertical prism around (cx, cz) from y0 to y1; no caps.
void column(Obj& o, double cx, double cz, double r, double y0, double y1, int sides) {
  for (int k = 0; k < sides; ++k) {
    const double a = 2 * std::numbers::pi * k / sides, b = 2 * std::numbers::pi * (k + 1) / sides;
    const double xa = cx + r * std::cos(a), za = cz + r * std::sin(a);
    const double xb = cx + r * std::cos(b), zb = cz + r * std::sin(b);
    o.face({{xa, y0, za}, {xa, y1, za}, {xb, y1, zb}, {xb, y0, zb}});
  }
}

constexpr int kNodes = 13;        // roof nodes per side
constexpr double kSpacing = 0.9;  // between node centres
constexpr double kNode = 0.15;    // node half-width
constexpr double kBeam = 0.08;    // beam half-width
constexpr double kRoof0 = 2.0, kRoof1 = 2.3;

double node_x(int i) {
  return (i - kNodes / 2) * kSpacing;
}

void roof(Obj& o) {
  const double ym = 0.5 * (kRoof0 + kRoof1);
  for (int i = 0; i < kNodes; ++i)
    for (int j = 0; j < kNodes; ++j) {
      const double x = node_x(i), z = node_x(j);
      box(o, {x - kNode, kRoof0, z - kNode}, {x + kNode, kRoof1, z + kNode});
      // Beams run between node faces; their ends are covered by the nodes.
      if (i + 1 < kNodes)
        box(o, {x + kNode, ym - kBeam, z - kBeam}, {node_x(i + 1) - kNode, ym + kBeam, z + kBeam}, "-x+x");
      if (j + 1 < kNodes)
        box(o, {x - kBeam, ym - kBeam, z + kNode}, {x + kBeam, ym + kBeam, node_x(j + 1) - kNode}, "-z+z");
    }
}

void columns(Obj& o) {
  // Under the inner nodes only, so the roof overhangs by one bay.
  for (int i = 1; i + 1 < kNodes; ++i)
    for (int j = 1; j + 1 < kNodes; ++j) column(o, node_x(i), node_x(j), 0.1, 0.0, kRoof0, 20);
}

void ground(Obj& o) {
  constexpr int tiles = 16;
  for (int i = 0; i < tiles; ++i)
    for (int j = 0; j < tiles; ++j) {
      const double x0 = i - tiles / 2, z0 = j - tiles / 2;
      o.face({{x0, 0, z0}, {x0, 0, z0 + 1}, {x0 + 1, 0, z0 + 1}, {x0 + 1, 0, z0}});
    }
}

bool write(const Obj& o, const std::string& file) {
  // Several build trees may generate the same file at once: each writes its
  // own temporary and renames it into place.
  const std::string tmp = file + ".part" + std::to_string(getpid());
  {
    std::ofstream out(tmp);
    out << "# nvis default scene: roof lattice on columns over a tiled ground "
           "(apps/shadows/make_scenes.cpp)\n";
    char line[128];
    for (const auto& v : o.vertices) {
      std::snprintf(line, sizeof line, "v %.17g %.17g %.17g\n", v[0], v[1], v[2]);
      out << line;
    }
    for (const auto& f : o.faces) {
      out << "f";
      for (auto i : f) out << ' ' << i;
      out << '\n';
    }
    if (!out.flush()) return false;
  }
  std::filesystem::rename(tmp, file);
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"nvis_make_scenes: the default scene's procedural lattice"};
  std::string out;
  app.add_option("out", out, "OBJ file to write")->required();
  CLI11_PARSE(app, argc, argv);
  Obj o;
  ground(o);
  roof(o);
  columns(o);
  std::filesystem::create_directories(std::filesystem::path(out).parent_path());
  if (!write(o, out)) {
    std::cerr << "nvis_make_scenes: cannot write " << out << "\n";
    return 1;
  }
  std::cout << "wrote " << out << ": " << o.faces.size() << " polygons\n";
  return 0;
}
