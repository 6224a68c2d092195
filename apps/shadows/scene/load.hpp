#pragma once
// Loads a scene file (JSON; the format is in docs/shadows.md). Mesh paths
// are relative to the scene file. Faces that are not convex and exactly
// planar are triangulated, faces without area are dropped, and both are
// counted in Scene::stats. A bad file throws nvis::Error naming the file and
// the element or line.
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "nvis/kernels/error.hpp"
#include "shadows/scene/json_fields.hpp"
#include "shadows/scene/mesh_io.hpp"
#include "shadows/scene/scene.hpp"
#include "shadows/scene/triangulate.hpp"

namespace nvis::scene {

namespace detail {

inline void add_face(Polygon p, std::uint32_t mesh, Scene& scene) {
  auto& st = scene.stats;
  p = without_collinear(without_repeats(p));
  if (p.size() < 3) {
    ++st.degenerate;
    return;
  }
  if (is_planar(p) && is_strictly_convex(p)) {
    if (p.size() <= max_face_vertices) {
      ++st.kept;
      scene.faces.push_back({std::move(p), mesh});
      return;
    }
    ++st.long_faces;
    for (auto& piece : convex_pieces(p, max_face_vertices)) {
      ++st.long_pieces;
      scene.faces.push_back({std::move(piece), mesh});
    }
    return;
  }
  ++st.triangulated;
  for (auto& t : triangulate(p)) {
    if (collinear(t[0], t[1], t[2])) {
      ++st.degenerate;
      continue;
    }
    ++st.triangles;
    scene.faces.push_back({std::move(t), mesh});
  }
}

inline void read_mesh(const Field& f, const std::filesystem::path& dir, Scene& scene) {
  Mesh mesh;
  mesh.file = (dir / f["file"].string()).lexically_normal().string();
  mesh.name = f.has("name") ? f["name"].string() : std::filesystem::path(mesh.file).filename().string();
  mesh.albedo = f.has("albedo") ? f["albedo"].vec3_or_scalar() : Vec3{0.7, 0.7, 0.7};
  for (double a : mesh.albedo)
    if (a < 0 || a > 1) f["albedo"].fail("albedo must lie in [0, 1]");
  const Matrix4 m = f.has("transform") ? read_transform(f["transform"]) : identity4();
  const PolygonSoup soup = read_polygon_soup(mesh.file);
  mesh.first = scene.faces.size();
  const auto id = static_cast<std::uint32_t>(scene.meshes.size());
  for (const auto& face : soup.faces) {
    Polygon p;
    for (const auto i : face) {
      p.push_back(apply(m, soup.vertices[i]));
      if (!is_finite(p.back()))
        (f.has("transform") ? f["transform"] : f)
            .fail("vertex " + std::to_string(i) + " of " + mesh.file +
                      " is not finite once transformed (the transform overflows the double range)",
                  "scene.transform_finite");
    }
    ++scene.stats.faces_read;
    add_face(std::move(p), id, scene);
  }
  mesh.count = scene.faces.size() - mesh.first;
  scene.meshes.push_back(std::move(mesh));
}

inline AreaLight read_light(const Field& f) {
  AreaLight light;
  const Field v = f["vertices"];
  for (std::size_t i = 0; i < v.size(); ++i) light.vertices.push_back(v[i].vec3());
  light.radiance = f["radiance"].vec3_or_scalar();
  for (double r : light.radiance)
    if (r < 0) f["radiance"].fail("radiance must be >= 0");
  light.two_sided = f.has("two_sided") && f["two_sided"].boolean();
  const Polygon p = without_repeats(light.vertices);
  if (p.size() < 3 || area(p) == 0 || detail::non_collinear_corner(p) == p.size())
    v.fail("the light has no area", "scene.light_degenerate");
  if (!is_planar(p)) v.fail("the light's vertices are not exactly coplanar", "scene.light_planar");
  light.vertices = without_collinear(p);
  if (!is_strictly_convex(light.vertices))
    v.fail("the light is not convex (or its vertices are not in boundary order)", "scene.light_convex");
  return light;
}

inline Camera read_camera(const Field& f, const Field* image) {
  Camera c;
  c.eye = f["eye"].vec3();
  c.target = f["target"].vec3();
  if (f.has("up")) c.up = f["up"].vec3();
  if (f.has("fov")) c.fov = f["fov"].positive();
  if (c.fov >= 180) f["fov"].fail("the field of view must be below 180 degrees");
  if (norm(cross(c.target - c.eye, c.up)) == 0) f.fail("eye, target and up must not be collinear");
  if (image) {
    const auto pixels = [](const Field& g) {
      const double x = g.positive();
      if (x != std::floor(x) || x > 16384) g.fail("expected a whole number of pixels up to 16384");
      return static_cast<int>(x);
    };
    if (image->has("width")) c.width = pixels((*image)["width"]);
    if (image->has("height")) c.height = pixels((*image)["height"]);
  }
  return c;
}

inline nlohmann::json parse_file(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw Error("scene.file_missing", file + ": scene file not found or unreadable");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::parse_error& e) {
    throw Error("scene.json", file + ": " + e.what());
  }
}

}  // namespace detail

inline Scene load_scene(const std::string& file) {
  const nlohmann::json json = detail::parse_file(file);
  const detail::Field root{json, file, ""};
  if (!json.is_object()) root.fail("the scene must be a JSON object");
  Scene scene;
  scene.source = file;
  const auto dir = std::filesystem::path(file).parent_path();
  const detail::Field meshes = root["meshes"];
  for (std::size_t i = 0; i < meshes.size(); ++i) detail::read_mesh(meshes[i], dir, scene);
  if (scene.faces.empty()) root.fail("the scene has no polygons with area", "scene.empty");
  const detail::Field lights = root["lights"];
  for (std::size_t i = 0; i < lights.size(); ++i) scene.lights.push_back(detail::read_light(lights[i]));
  if (scene.lights.empty()) lights.fail("the scene has no light", "scene.no_light");
  if (root.has("image")) {
    const detail::Field image = root["image"];
    scene.camera = detail::read_camera(root["camera"], &image);
  } else {
    scene.camera = detail::read_camera(root["camera"], nullptr);
  }
  if (root.has("exposure")) scene.exposure = root["exposure"].positive();
  return scene;
}

}  // namespace nvis::scene
