#pragma once
// Typed reads of scene-file fields; an error names the file and the
// element's path (for example "lights[1].radiance").
#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

#include "nvis/kernels/error.hpp"
#include "shadows/scene/transform.hpp"
#include "shadows/scene/vec3.hpp"

namespace nvis::scene::detail {

struct Field {
  const nlohmann::json& value;
  std::string file, path;

  [[noreturn]] void fail(const std::string& what, const std::string& rule = "scene.field") const {
    throw Error(rule, file + ": " + path + ": " + what);
  }
  bool has(const std::string& key) const { return value.is_object() && value.contains(key); }
  Field operator[](const std::string& key) const {
    if (!has(key)) fail("missing field '" + key + "'");
    return {value.at(key), file, path.empty() ? key : path + "." + key};
  }
  Field operator[](std::size_t i) const { return {value.at(i), file, path + "[" + std::to_string(i) + "]"}; }
  std::size_t size() const {
    if (!value.is_array()) fail("expected an array");
    return value.size();
  }
  double number() const {
    if (!value.is_number()) fail("expected a number");
    const double x = value.get<double>();
    if (!std::isfinite(x)) fail("expected a finite number", "scene.vertex_finite");
    return x;
  }
  double positive() const {
    const double x = number();
    if (!(x > 0)) fail("expected a positive number");
    return x;
  }
  std::string string() const {
    if (!value.is_string()) fail("expected a string");
    return value.get<std::string>();
  }
  bool boolean() const {
    if (!value.is_boolean()) fail("expected true or false");
    return value.get<bool>();
  }
  Vec3 vec3() const {
    if (size() != 3) fail("expected 3 numbers");
    return {(*this)[0].number(), (*this)[1].number(), (*this)[2].number()};
  }
  // A number s means (s, s, s).
  Vec3 vec3_or_scalar() const {
    if (value.is_number()) {
      const double s = number();
      return {s, s, s};
    }
    return vec3();
  }
  Matrix4 matrix4() const {
    if (size() != 4) fail("expected 4 rows of 4 numbers");
    Matrix4 m{};
    for (std::size_t i = 0; i < 4; ++i) {
      const Field row = (*this)[i];
      if (row.size() != 4) row.fail("expected 4 numbers");
      for (std::size_t j = 0; j < 4; ++j) m[i][j] = row[j].number();
    }
    if (!is_affine(m)) fail("the last row must be [0, 0, 0, 1] (affine transforms only)");
    return m;
  }
};

// {"matrix": 4x4} or {"translate": v, "rotate": r, "scale": s}, where r is
// {"axis": v, "degrees": a} or a list of those applied first to last.
inline Matrix4 read_transform(const Field& f) {
  if (f.has("matrix")) return f["matrix"].matrix4();
  Matrix4 m = identity4();
  if (f.has("scale")) m = scaling(f["scale"].vec3_or_scalar()) * m;
  if (f.has("rotate")) {
    const Field r = f["rotate"];
    const auto one = [](const Field& e) {
      const Vec3 axis = e["axis"].vec3();
      if (norm(axis) == 0) e.fail("the rotation axis is zero");
      return rotation(axis, e["degrees"].number());
    };
    if (r.value.is_array())
      for (std::size_t i = 0; i < r.size(); ++i) m = one(r[i]) * m;
    else
      m = one(r) * m;
  }
  if (f.has("translate")) m = translation(f["translate"].vec3()) * m;
  return m;
}

}  // namespace nvis::scene::detail
