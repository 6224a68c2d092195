// Scene files: the bundled scenes load, each bad-file rule is reported with
// the file and element, and faces are kept, triangulated or dropped as the
// exact layers need (convex and exactly planar, or triangles).
#include <rapidcheck.h>
#include <rapidcheck/catch.h>
#include <unistd.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

#include "nvis/geometry/face.hpp"
#include "nvis/kernels/kernels.hpp"
#include "shadows/scene/hash.hpp"
#include "shadows/scene/load.hpp"

namespace fs = std::filesystem;
using namespace nvis::scene;

namespace {

// A fresh folder per test case, with files written into it.
struct TempDir {
  fs::path dir;
  explicit TempDir(const std::string& name)
      : dir(fs::temp_directory_path() / ("nvis_test_scene_" + std::to_string(getpid()) + "_" + name)) {
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  ~TempDir() { fs::remove_all(dir); }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(dir / name) << text;
    return (dir / name).string();
  }
};

const std::string kQuadObj = "v 0 0 0\nv 1 0 0\nv 1 0 1\nv 0 0 1\nf 1 2 3 4\n";
const std::string kLight = R"({"vertices": [[0, 2, 0], [1, 2, 0], [1, 2, 1], [0, 2, 1]], "radiance": 5})";
const std::string kCamera = R"("camera": {"eye": [0.5, 1, 3], "target": [0.5, 0, 0.5]})";

std::string scene_json(const std::string& meshes, const std::string& lights = "[" + kLight + "]") {
  return "{\"meshes\": " + meshes + ", \"lights\": " + lights + ", " + kCamera + "}";
}

// The Error a load throws: its rule and message.
std::pair<std::string, std::string> load_error(const std::string& file) {
  try {
    load_scene(file);
  } catch (const nvis::Error& e) {
    return {e.rule(), e.what()};
  }
  return {"", ""};
}

Scene load_faces(const std::string& obj, const std::string& name) {
  TempDir t(name);
  t.write("m.obj", obj);
  return load_scene(t.write("s.json", scene_json(R"([{"file": "m.obj"}])")));
}

double total_area(const Scene& s) {
  double a = 0;
  for (const auto& f : s.faces) a += area(f.vertices);
  return a;
}

}  // namespace

TEST_CASE("the bundled Cornell box loads from OBJ, OFF and PLY with its transforms") {
  const Scene s = load_scene(std::string(NVIS_SCENES_DIR) + "/cornell.json");
  CHECK(s.meshes.size() == 5);
  CHECK(s.faces.size() == 15);
  CHECK(s.stats.kept == 15);  // rotations about y keep the boxes' quads exactly planar
  CHECK(s.lights.size() == 1);
  CHECK(s.camera.width == 800);
  CHECK(s.camera.height == 600);
  // The tall box: scaled to height 3.3, so its top is at y = 3.3.
  const Mesh& tall = s.meshes[4];
  double top = 0;
  for (std::size_t i = tall.first; i < tall.first + tall.count; ++i)
    for (const auto& v : s.faces[i].vertices) top = std::max(top, v[1]);
  CHECK(top == Approx(3.3));
}

TEST_CASE("the generated default scene has about 5,000 convex polygons and one quad light") {
  const Scene s = load_scene(std::string(NVIS_SCENES_DIR) + "/default.json");
  CHECK(s.faces.size() > 4500);
  CHECK(s.faces.size() < 5500);
  CHECK(s.stats.kept == s.faces.size());
  CHECK(s.lights.size() == 1);
  CHECK(s.lights[0].vertices.size() == 4);
}

TEST_CASE("bad scene files are errors naming the file and the element") {
  TempDir t("bad");
  t.write("quad.obj", kQuadObj);
  const auto check = [&](const std::string& name, const std::string& json, const std::string& rule,
                         const std::string& mentions) {
    const auto [r, what] = load_error(t.write(name, json));
    INFO(name << ": " << what);
    CHECK(r == rule);
    CHECK(what.find(mentions) != std::string::npos);
  };
  check("missing.json", scene_json(R"([{"file": "nowhere.obj"}])"), "scene.mesh_missing", "nowhere.obj");
  t.write("nan.obj", "v 0 0 0\nv 1 0 0\nv nan 0 1\nf 1 2 3\n");
  check("nan.json", scene_json(R"([{"file": "nan.obj"}])"), "scene.vertex_finite", "nan.obj:3");
  check("nonconvex.json",
        scene_json(R"([{"file": "quad.obj"}])",
                   R"([{"vertices": [[0, 2, 0], [2, 2, 0], [1, 2, 0.2], [1, 2, 2]], "radiance": 1}])"),
        "scene.light_convex", "lights[0].vertices");
  check("nonplanar.json",
        scene_json(R"([{"file": "quad.obj"}])",
                   R"([{"vertices": [[0, 2, 0], [1, 2, 0], [1, 2.5, 1], [0, 2, 1]], "radiance": 1}])"),
        "scene.light_planar", "lights[0]");
  check("flatlight.json",
        scene_json(R"([{"file": "quad.obj"}])",
                   R"([{"vertices": [[0, 2, 0], [1, 2, 0], [2, 2, 0]], "radiance": 1}])"),
        "scene.light_degenerate", "lights[0]");
  check("empty.json", scene_json("[]"), "scene.empty", "empty.json");
  t.write("flat.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n");
  check("flatmesh.json", scene_json(R"([{"file": "flat.obj"}])"), "scene.empty", "no polygons");
  check("nolight.json", scene_json(R"([{"file": "quad.obj"}])", "[]"), "scene.no_light", "lights");
  check("syntax.json", "{\"meshes\": [\n  {\"file\": \"quad.obj\",}\n]}", "scene.json", "line 2");
  check("field.json",
        R"({"meshes": [{"file": "quad.obj"}], "lights": [)" + kLight + R"(], "camera": {"target": [0,0,0]}})",
        "scene.field", "camera: missing field 'eye'");
  check("albedo.json", scene_json(R"([{"file": "quad.obj", "albedo": [0.5, 2, 0.5]}])"), "scene.field",
        "meshes[0].albedo");
  check("matrix.json",
        scene_json(
            R"([{"file": "quad.obj", "transform": {"matrix": [[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,1,0,1]]}}])"),
        "scene.field", "meshes[0].transform.matrix");
  t.write("index.obj", "v 0 0 0\nv 1 0 0\nv 1 0 1\nf 1 2 7\n");
  check("index.json", scene_json(R"([{"file": "index.obj"}])"), "scene.face_index", "index.obj");
  t.write("bad.off", "OFF\n3 1 0\n0 0 0\n1 0\n");
  check("off.json", scene_json(R"([{"file": "bad.off"}])"), "scene.mesh_read", "bad.off");
  t.write("m.stl", "solid x\nendsolid x\n");
  check("format.json", scene_json(R"([{"file": "m.stl"}])"), "scene.mesh_format", "m.stl");
  t.write("short.obj", "v 0 0 0\nv 1 0 0\nv 1 0 1\nf 1 2 3\nf 1 2\n");
  check("short.json", scene_json(R"([{"file": "short.obj"}])"), "scene.face_short", "short.obj:5");
  t.write("big.obj", "v 0 0 0\nv 1e10 0 0\nv 1e10 0 1e10\nf 1 2 3\n");
  check("overflow.json", scene_json(R"([{"file": "big.obj", "transform": {"scale": 1e300}}])"),
        "scene.transform_finite", "meshes[0].transform");
  CHECK(load_error((t.dir / "absent.json").string()).first == "scene.file_missing");
}

TEST_CASE(
    "a convex face longer than make_face accepts is read whole and split into convex pieces of its area") {
  // make_face<K, 3> refuses more than max_face_points(3) points; the loader
  // splits before that bound, and every piece is a face make_face accepts.
  STATIC_REQUIRE(max_face_vertices >= 3);
  REQUIRE(max_face_vertices <= nvis::detail::max_face_points(3));
  const int k = 600;
  std::string obj;
  Polygon p;
  for (int i = 0; i < k; ++i) {
    const double a = 2 * std::numbers::pi * i / k;
    p.push_back({std::round(1e9 * std::cos(a)), 0.0, std::round(1e9 * std::sin(a))});
    obj += "v " + std::to_string(p.back()[0]) + " 0 " + std::to_string(p.back()[2]) + "\n";
  }
  REQUIRE(is_strictly_convex(p));
  obj += "f";
  for (int i = k; i >= 1; --i) obj += " " + std::to_string(i);  // facing +y
  // A triangle after it: tinyobjloader keeps a face's size in a byte, and
  // read as 600 mod 256 vertices the long face would shift every later one.
  obj += "\nf 1 2 3\n";
  Scene s = load_faces(obj, "long");
  CHECK(s.stats.long_faces == 1);
  REQUIRE(s.faces.size() == 1 + (k - 2 + max_face_vertices - 3) / (max_face_vertices - 2));
  CHECK(s.faces.back().vertices == Polygon{p[0], p[1], p[2]});
  s.faces.pop_back();
  double sum = 0;
  for (const auto& f : s.faces) {
    CHECK(f.vertices.size() <= max_face_vertices);
    CHECK(is_strictly_convex(f.vertices));
    std::vector<nvis::Point<3>> pts;
    for (const auto& v : f.vertices) pts.push_back({v[0], v[1], v[2]});
    CHECK_NOTHROW(nvis::make_face<nvis::Filtered, 3>(pts));
    sum += area(f.vertices);
  }
  // The pieces tile the polygon: the shoelace area of the whole, exactly
  // representable corners, agrees to rounding.
  CHECK(std::abs(sum - area(p)) <= 1e-12 * area(p));
}

TEST_CASE("faces: convex planar kept, non-convex and non-planar triangulated, degenerate dropped") {
  // An L-shaped hexagon (non-convex, planar): 4 triangles of total area 3.
  const Scene l = load_faces("v 0 0 0\nv 2 0 0\nv 2 0 1\nv 1 0 1\nv 1 0 2\nv 0 0 2\nf 1 2 3 4 5 6\n", "l");
  CHECK(l.stats.triangulated == 1);
  CHECK(l.stats.triangles == 4);
  CHECK(total_area(l) == Approx(3.0));
  // A twisted quad (non-planar): 2 triangles.
  const Scene twisted = load_faces("v 0 0 0\nv 1 0 0\nv 1 1 1\nv 0 0 1\nf 1 2 3 4\n", "twisted");
  CHECK(twisted.stats.triangles == 2);
  // A square with a vertex on an edge and a repeated vertex stays one quad.
  const Scene sq = load_faces("v 0 0 0\nv 1 0 0\nv 2 0 0\nv 2 0 2\nv 0 0 2\nf 1 2 3 3 4 5\n", "sq");
  REQUIRE(sq.faces.size() == 1);
  CHECK(sq.faces[0].vertices.size() == 4);
  CHECK(sq.stats.kept == 1);
  // CRLF line ends are fine.
  CHECK(load_faces("v 0 0 0\r\nv 1 0 0\r\nv 1 0 1\r\nf 1 2 3\r\n", "crlf").faces.size() == 1);
  // Zero-area faces are dropped and counted.
  const Scene d = load_faces(kQuadObj + "f 1 1 2\nf 1 2 1 2\n", "degenerate");
  CHECK(d.faces.size() == 1);
  CHECK(d.stats.degenerate == 2);
  CHECK(d.stats.faces_read == 3);
}

TEST_CASE("transforms: translate, rotate, scale equal the matrix they stand for") {
  TempDir t("transform");
  t.write("quad.obj", kQuadObj);
  const auto first_vertex = [&](const std::string& transform) {
    const Scene s = load_scene(
        t.write("s.json", scene_json(R"([{"file": "quad.obj", "transform": )" + transform + "}]")));
    return s.faces[0].vertices[2];  // (1, 0, 1) before the transform
  };
  const Vec3 a =
      first_vertex(R"({"scale": 2, "rotate": {"axis": [0, 1, 0], "degrees": 90}, "translate": [10, 0, 0]})");
  // scale -> (2, 0, 2); rotating +90 degrees about y maps (x, z) to (z, -x) -> (2, 0, -2); then +10 in x.
  CHECK(a[0] == Approx(12));
  CHECK(a[1] == Approx(0).margin(1e-12));
  CHECK(a[2] == Approx(-2));
  const Vec3 b = first_vertex(R"({"matrix": [[0, 0, 2, 10], [0, 2, 0, 0], [-2, 0, 0, 0], [0, 0, 0, 1]]})");
  for (int i = 0; i < 3; ++i) CHECK(b[std::size_t(i)] == Approx(a[std::size_t(i)]).margin(1e-12));
}

TEST_CASE("exact convexity: regular polygons are convex in either winding; swapping two vertices is not") {
  rc::prop("convex iff in boundary order", [] {
    const int k = *rc::gen::inRange(5, 12);  // in a square, swapping opposite corners only reverses it
    const double r = *rc::gen::inRange(1, 1000);
    Polygon p;
    for (int i = 0; i < k; ++i) {
      const double a = 2 * std::numbers::pi * i / k;
      p.push_back({std::round(r * std::cos(a) * 1e6), 5.0, std::round(r * std::sin(a) * 1e6)});
    }
    RC_ASSERT(is_planar(p));
    RC_ASSERT(is_strictly_convex(without_collinear(p)));
    RC_ASSERT(is_strictly_convex(Polygon(p.rbegin(), p.rend())));
    const auto i = std::size_t(*rc::gen::inRange(0, k)),
               j = (i + 1 + std::size_t(*rc::gen::inRange(0, k - 2))) % std::size_t(k);
    std::swap(p[i], p[j]);
    if (std::abs(int(i) - int(j)) != 1 && std::abs(int(i) - int(j)) != k - 1)
      RC_ASSERT(!is_strictly_convex(p));
  });
}

TEST_CASE("triangulating a star-shaped polygon keeps its area and its vertices") {
  rc::prop("area preserved", [] {
    const int k = *rc::gen::inRange(3, 20);
    Polygon p;
    for (int i = 0; i < k; ++i) {
      const double a = 2 * std::numbers::pi * i / k, r = *rc::gen::inRange(1, 100);
      p.push_back({r * std::cos(a), r * std::sin(a), 0.0});
    }
    double shoelace = 0;
    for (int i = 0; i < k; ++i) shoelace += cross(p[std::size_t(i)], p[std::size_t((i + 1) % k)])[2];
    double sum = 0;
    const auto tris = triangulate(p);
    RC_ASSERT(tris.size() == std::size_t(k - 2));
    for (const auto& t : tris) {
      sum += area(t);
      for (const auto& v : t) RC_ASSERT(std::find(p.begin(), p.end(), v) != p.end());
    }
    RC_ASSERT(std::abs(sum - 0.5 * shoelace) <= 1e-9 * std::abs(shoelace));
  });
}

TEST_CASE("content hashes change with the geometry and only the image hash with the camera") {
  Scene s = load_faces(kQuadObj, "hash");
  const auto g = geometry_hash(s), im = image_hash(s);
  s.camera.fov = 30;
  CHECK(geometry_hash(s) == g);
  CHECK(image_hash(s) != im);
  s.faces[0].vertices[0][0] = 1e-300;
  CHECK(geometry_hash(s) != g);
}
