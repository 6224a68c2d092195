// `nvis_make_meshes`: the real-mesh scenes' generated inputs (scripts/meshes.sh
// runs it on meshes that Debian packages ship):
//   nvis_make_meshes ground OUT.obj N HALF   N x N square tiles on y = 0 over
//                                            [-HALF, HALF]^2, wound to face +y
//   nvis_make_meshes loop IN OUT.off         one step of Loop subdivision
//   nvis_make_meshes decimate IN OUT.off F   edge collapse down to about F faces
// Subdivision and decimation are CGAL's (Subdivision_method_3,
// Surface_mesh_simplification) on a Surface_mesh of doubles; both are
// deterministic, so the outputs have fixed checksums (scenes/meshes.sha256).
// Output is written to a temporary name and renamed, as make_scenes does.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Subdivision_method_3/subdivision_methods_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Count_stop_predicate.h>
#include <CGAL/Surface_mesh_simplification/edge_collapse.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;

std::string temporary(const std::string& file) {
  return file + ".part" + std::to_string(getpid());
}

bool finish(const std::string& tmp, const std::string& file) {
  std::error_code ec;
  std::filesystem::rename(tmp, file, ec);
  if (ec)
    std::cerr << "nvis_make_meshes: cannot rename " << tmp << " to " << file << ": " << ec.message() << "\n";
  return !ec;
}

bool write_ground(const std::string& file, int n, double half) {
  const std::string tmp = temporary(file);
  {
    std::ofstream out(tmp);
    out << "# nvis ground: " << n << " x " << n << " tiles (apps/shadows/make_meshes.cpp)\n";
    char line[128];
    for (int i = 0; i <= n; ++i)
      for (int j = 0; j <= n; ++j) {
        std::snprintf(line, sizeof line, "v %.17g 0 %.17g\n", -half + 2 * half * i / n,
                      -half + 2 * half * j / n);
        out << line;
      }
    const auto id = [n](int i, int j) { return i * (n + 1) + j + 1; };
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        out << "f " << id(i, j) << ' ' << id(i, j + 1) << ' ' << id(i + 1, j + 1) << ' ' << id(i + 1, j)
            << '\n';
    if (!out.flush()) return false;
  }
  return finish(tmp, file);
}

bool read(const std::string& file, Mesh& m) {
  if (!CGAL::IO::read_polygon_mesh(file, m) || m.is_empty()) {
    std::cerr << "nvis_make_meshes: " << file << ": not a readable polygon mesh\n";
    return false;
  }
  return true;
}

bool write(const Mesh& m, const std::string& file) {
  const std::string tmp = temporary(file);
  if (!CGAL::IO::write_OFF(tmp, m, CGAL::parameters::stream_precision(17))) return false;
  return finish(tmp, file);
}

// Loop subdivision (once) or edge-collapse decimation to `faces` faces.
int transform(const std::string& in, const std::string& out, bool loop, std::size_t faces) {
  Mesh m;
  if (!read(in, m)) return 1;
  if (loop) {
    CGAL::Subdivision_method_3::Loop_subdivision(m, CGAL::parameters::number_of_iterations(1));
  } else {
    namespace SMS = CGAL::Surface_mesh_simplification;
    // CGAL 5.5 stops on an edge count: a closed triangle mesh has 3F/2 edges.
    SMS::edge_collapse(m, SMS::Count_stop_predicate<Mesh>(faces * 3 / 2));
    m.collect_garbage();
  }
  if (!write(m, out)) {
    std::cerr << "nvis_make_meshes: cannot write " << out << "\n";
    return 1;
  }
  std::cout << "wrote " << out << ": " << m.number_of_faces() << " faces\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"nvis_make_meshes: the real-mesh scenes' grounds and derived meshes"};
  app.require_subcommand(1);
  std::string in, out;
  int tiles = 0;
  double half = 0;
  std::size_t faces = 0;
  auto* ground = app.add_subcommand("ground", "a square ground of N x N tiles, HALF its half width");
  ground->add_option("out", out, "OBJ file")->required();
  ground->add_option("tiles", tiles, "tiles per side")->required()->check(CLI::Range(1, 4096));
  ground->add_option("half", half, "half width")->required()->check(CLI::PositiveNumber);
  auto* loop = app.add_subcommand("loop", "one step of Loop subdivision");
  auto* decimate = app.add_subcommand("decimate", "edge-collapse decimation to FACES faces");
  for (auto* c : {loop, decimate}) {
    c->add_option("in", in, "input mesh")->required();
    c->add_option("out", out, "OFF file")->required();
  }
  decimate->add_option("faces", faces, "faces to keep")->required()->check(CLI::PositiveNumber);
  CLI11_PARSE(app, argc, argv);
  if (ground->parsed()) return write_ground(out, tiles, half) ? 0 : 1;
  return transform(in, out, loop->parsed(), faces);
}
