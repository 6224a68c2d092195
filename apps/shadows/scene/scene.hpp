#pragma once
// A scene for soft shadows: convex planar polygons (the receivers and
// occluders), convex polygonal Lambertian area lights, a pinhole camera.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "shadows/scene/polygon.hpp"
#include "shadows/scene/vec3.hpp"

namespace nvis::scene {

struct Mesh {
  std::string name;   // as given, or the file name
  std::string file;   // resolved path
  Vec3 albedo;        // diffuse reflectance per RGB channel, in [0, 1]
  std::size_t first;  // its polygons are polygons[first, first + count)
  std::size_t count;
};

// A face of the scene: convex, exactly planar, no repeated or collinear
// vertices (see polygon.hpp).
struct Face {
  Polygon vertices;
  std::uint32_t mesh;
};

// A uniform Lambertian emitter: convex and exactly planar. It emits on the
// side its vertices wind counter-clockwise around (right-hand rule), or on
// both sides when two_sided.
struct AreaLight {
  Polygon vertices;
  Vec3 radiance;
  bool two_sided = false;
  Vec3 normal() const { return normalize(newell_normal(vertices)); }
  bool emits_towards(const Vec3& x) const {
    const double side = dot(newell_normal(vertices), x - vertices[0]);
    return two_sided ? side != 0 : side > 0;
  }
  // Whether the light can give a point x with normal n any irradiance: it
  // emits towards x and a corner lies above x's horizon. A convex light
  // wholly on or below the horizon plane has Lambert's integrand
  // cos <= 0 everywhere, so its irradiance is 0 whatever x sees of it, as
  // the sampler's zero weight for such a sample (render.cpp) says too.
  bool reaches(const Vec3& x, const Vec3& n) const {
    if (!emits_towards(x)) return false;
    for (const Vec3& c : vertices)
      if (dot(n, c - x) > 0) return true;
    return false;
  }
};

struct Camera {
  Vec3 eye{0, 0, 5}, target{0, 0, 0}, up{0, 1, 0};
  double fov = 45;  // vertical field of view, degrees
  int width = 800, height = 600;
};

// What loading did to the input faces, so a user can see what was changed.
struct LoadStats {
  std::size_t faces_read = 0;    // faces in the mesh files
  std::size_t kept = 0;          // convex planar faces kept as they are
  std::size_t triangulated = 0;  // non-convex or non-planar faces split
  std::size_t triangles = 0;     // triangles those produced
  std::size_t degenerate = 0;    // faces or triangles without area, dropped
  std::size_t long_faces = 0;    // convex faces of more than max_face_vertices, split
  std::size_t long_pieces = 0;   // pieces those produced
};

// The most vertices of one face: make_face<K, 3> refuses more (its facet
// search is bounded, nvis/geometry/face.hpp), so longer convex faces are
// split into fans of convex pieces at load.
inline constexpr std::size_t max_face_vertices = 256;

struct Scene {
  std::string source;  // the scene file
  std::vector<Mesh> meshes;
  std::vector<Face> faces;
  std::vector<AreaLight> lights;
  Camera camera;
  double exposure = 1.0;  // multiplies radiance before tone mapping
  LoadStats stats;
};

}  // namespace nvis::scene
