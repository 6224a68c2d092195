#pragma once
// Reads a mesh file as a polygon soup: OBJ with tinyobjloader (link
// tinyobjloader::tinyobjloader_double, which reads doubles), OFF and PLY with
// CGAL's polygon-soup I/O. Errors name the file and, where the reader lets
// us know it, the line; otherwise the vertex or face.
#include <tiny_obj_loader.h>

#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Simple_cartesian.h>

#include <cmath>
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "nvis/kernels/error.hpp"
#include "nvis/scene/vec3.hpp"

namespace nvis::scene {

struct PolygonSoup {
  std::vector<Vec3> vertices;
  std::vector<std::vector<std::size_t>> faces;
  std::vector<std::size_t> vertex_line;  // 1-based source line per vertex, or empty
};

namespace detail {

// tinyobjloader reads an unparsable coordinate such as "nan" as 0, so the
// vertex lines are checked here first; this is a check, not a parser.
inline std::vector<std::size_t> check_obj_vertex_lines(const std::string& file) {
  std::ifstream in(file);
  std::vector<std::size_t> lines;
  std::string line;
  for (std::size_t number = 1; std::getline(in, line); ++number) {
    if (!line.empty() && line.back() == '\r') line.pop_back();  // CRLF files
    if (line.size() < 2 || line[0] != 'v' || (line[1] != ' ' && line[1] != '\t')) continue;
    std::istringstream fields(line.substr(2));
    for (int c = 0; c < 3; ++c) {
      std::string token;
      fields >> token;
      char* end = nullptr;
      const double x = std::strtod(token.c_str(), &end);
      if (token.empty() || *end != '\0' || !std::isfinite(x))
        throw Error("scene.vertex_finite", file + ":" + std::to_string(number) + ": vertex coordinate '" + token +
                                               "' is not a finite number");
    }
    lines.push_back(number);
  }
  return lines;
}

inline PolygonSoup read_obj(const std::string& file) {
  PolygonSoup soup;
  soup.vertex_line = check_obj_vertex_lines(file);
  tinyobj::ObjReaderConfig config;
  config.triangulate = false;
  config.vertex_color = false;
  tinyobj::ObjReader reader;
  if (!reader.ParseFromFile(file, config))
    throw Error("scene.mesh_read", file + ": " + (reader.Error().empty() ? "cannot parse OBJ" : reader.Error()));
  const auto& v = reader.GetAttrib().vertices;
  for (std::size_t i = 0; i + 2 < v.size(); i += 3) soup.vertices.push_back({v[i], v[i + 1], v[i + 2]});
  for (const auto& shape : reader.GetShapes()) {
    std::size_t next = 0;
    for (const auto count : shape.mesh.num_face_vertices) {
      std::vector<std::size_t> face;
      for (std::size_t k = 0; k < count; ++k) {
        const int index = shape.mesh.indices[next++].vertex_index;
        if (index < 0 || static_cast<std::size_t>(index) >= soup.vertices.size())
          throw Error("scene.face_index", file + ": face " + std::to_string(soup.faces.size()) +
                                              " refers to a vertex that does not exist");
        face.push_back(static_cast<std::size_t>(index));
      }
      soup.faces.push_back(std::move(face));
    }
  }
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
        throw Error("scene.face_index",
                    file + ": face " + std::to_string(f) + " refers to vertex " + std::to_string(index) +
                        ", which does not exist");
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
      throw Error("scene.vertex_finite", file + ": vertex " + std::to_string(i) + " has a NaN or infinite coordinate");
  return soup;
}

}  // namespace nvis::scene
