#pragma once
// Reads a mesh file as a polygon soup: OBJ with tinyobjloader (link
// tinyobjloader::tinyobjloader_double, which reads doubles), OFF and PLY with
// CGAL's polygon-soup I/O. Errors name the file and, where the reader lets
// us know it, the line; otherwise the vertex or face.
#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Simple_cartesian.h>
#include <tiny_obj_loader.h>

#include <cmath>
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "nvis/kernels/error.hpp"
#include "shadows/scene/vec3.hpp"

namespace nvis::scene {

struct PolygonSoup {
  std::vector<Vec3> vertices;
  std::vector<std::vector<std::size_t>> faces;
  std::vector<std::size_t> vertex_line;  // 1-based source line per vertex, or empty
};

namespace detail {

// What the pre-pass over an OBJ file's lines found: each vertex's line,
// and each face line's vertex count.
struct ObjLines {
  std::vector<std::size_t> vertex_line;
  std::vector<std::size_t> face_size;
};

// A face line's vertex count. Fewer than three is refused: tinyobjloader
// keeps such a face and the loader would drop it as degenerate, so a file
// cut short in its face list would load silently.
inline std::size_t obj_face_size(const std::string& file, std::size_t number, const std::string& line) {
  std::istringstream fields(line.substr(2));
  std::size_t count = 0;
  for (std::string token; fields >> token && token[0] != '#';) ++count;
  if (count < 3)
    throw Error("scene.face_short", file + ":" + std::to_string(number) +
                                        ": a face needs at least 3 vertices, this one has " +
                                        std::to_string(count) + " (is the file truncated?)");
  return count;
}

inline void check_obj_vertex_line(const std::string& file, std::size_t number, const std::string& line) {
  std::istringstream fields(line.substr(2));
  for (int c = 0; c < 3; ++c) {
    std::string token;
    fields >> token;
    char* end = nullptr;
    const double x = std::strtod(token.c_str(), &end);
    if (token.empty() || *end != '\0' || !std::isfinite(x))
      throw Error("scene.vertex_finite", file + ":" + std::to_string(number) + ": vertex coordinate '" +
                                             token + "' is not a finite number");
  }
}

inline bool obj_record(const std::string& line, char kind) {
  return line.size() >= 2 && line[0] == kind && (line[1] == ' ' || line[1] == '\t');
}

// tinyobjloader reads an unparsable coordinate such as "nan" as 0, and
// keeps a face's vertex count in a byte (a face of 300 vertices comes back
// with 44), so the vertex and face lines are checked, and the faces' sizes
// counted, here first; this is a check, not a parser.
inline ObjLines check_obj_lines(const std::string& file) {
  std::ifstream in(file);
  ObjLines out;
  std::string line;
  for (std::size_t number = 1; std::getline(in, line); ++number) {
    if (!line.empty() && line.back() == '\r') line.pop_back();  // CRLF files
    if (obj_record(line, 'f')) out.face_size.push_back(obj_face_size(file, number, line));
    if (obj_record(line, 'v')) {
      check_obj_vertex_line(file, number, line);
      out.vertex_line.push_back(number);
    }
  }
  return out;
}

// The faces from tinyobjloader's index lists, cut by the sizes the line
// pass counted (tinyobjloader's own are those modulo 256).
inline void obj_faces(const std::string& file, const tinyobj::ObjReader& reader, const ObjLines& lines,
                      PolygonSoup& soup) {
  std::size_t face = 0;
  for (const auto& shape : reader.GetShapes()) {
    std::size_t next = 0;
    for (const auto stored : shape.mesh.num_face_vertices) {
      if (face >= lines.face_size.size() || lines.face_size[face] % 256 != stored)
        throw Error("scene.mesh_read", file + ": face " + std::to_string(face) + " was not read as written");
      std::vector<std::size_t> f;
      for (std::size_t k = 0; k < lines.face_size[face]; ++k) {
        const int index = next < shape.mesh.indices.size() ? shape.mesh.indices[next++].vertex_index : -1;
        if (index < 0 || static_cast<std::size_t>(index) >= soup.vertices.size())
          throw Error("scene.face_index",
                      file + ": face " + std::to_string(face) + " refers to a vertex that does not exist");
        f.push_back(static_cast<std::size_t>(index));
      }
      soup.faces.push_back(std::move(f));
      ++face;
    }
  }
  if (face != lines.face_size.size())
    throw Error("scene.mesh_read", file + ": " + std::to_string(lines.face_size.size()) +
                                       " face lines, but " + std::to_string(face) + " faces read");
}

inline PolygonSoup read_obj(const std::string& file) {
  PolygonSoup soup;
  const ObjLines lines = check_obj_lines(file);
  soup.vertex_line = lines.vertex_line;
  tinyobj::ObjReaderConfig config;
  config.triangulate = false;
  config.vertex_color = false;
  tinyobj::ObjReader reader;
  if (!reader.ParseFromFile(file, config))
    throw Error("scene.mesh_read",
                file + ": " + (reader.Error().empty() ? "cannot parse OBJ" : reader.Error()));
  const auto& v = reader.GetAttrib().vertices;
  for (std::size_t i = 0; i + 2 < v.size(); i += 3) soup.vertices.push_back({v[i], v[i + 1], v[i + 2]});
  obj_faces(file, reader, lines, soup);
  return soup;
}

inline PolygonSoup read_cgal_soup(const std::string& file) {
  using Point = CGAL::Simple_cartesian<double>::Point_3;
  std::vector<Point> points;
  PolygonSoup soup;
  if (!CGAL::IO::read_polygon_soup(file, points, soup.faces))
    throw Error("scene.mesh_read", file + ": not a readable polygon soup (malformed header, vertex or face)");
  for (const auto& p : points) soup.vertices.push_back({p.x(), p.y(), p.z()});
  for (std::size_t f = 0; f < soup.faces.size(); ++f)
    for (const auto index : soup.faces[f])
      if (index >= soup.vertices.size())
        throw Error("scene.face_index", file + ": face " + std::to_string(f) + " refers to vertex " +
                                            std::to_string(index) + ", which does not exist");
  return soup;
}

inline std::string lower_extension(const std::string& file) {
  std::string ext = std::filesystem::path(file).extension().string();
  for (auto& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

}  // namespace detail

inline PolygonSoup read_polygon_soup(const std::string& file) {
  if (!std::filesystem::is_regular_file(file))
    throw Error("scene.mesh_missing", file + ": mesh file not found");
  const std::string ext = detail::lower_extension(file);
  PolygonSoup soup;
  if (ext == ".obj")
    soup = detail::read_obj(file);
  else if (ext == ".off" || ext == ".ply")
    soup = detail::read_cgal_soup(file);
  else
    throw Error("scene.mesh_format", file + ": unknown mesh format '" + ext + "' (use .obj, .off or .ply)");
  for (std::size_t i = 0; i < soup.vertices.size(); ++i)
    if (!is_finite(soup.vertices[i]))
      throw Error("scene.vertex_finite",
                  file + ": vertex " + std::to_string(i) + " has a NaN or infinite coordinate");
  return soup;
}

}  // namespace nvis::scene
