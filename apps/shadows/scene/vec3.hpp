#pragma once
// The renderer's 3-vectors: plain doubles, no kernel. Exactness lives in the
// predicates (polygon.hpp); shading and sampling are floating-point by nature.
// A struct of the scene namespace rather than std::array, so that its
// operators are found by argument-dependent lookup everywhere.
#include <array>
#include <cmath>
#include <cstddef>

namespace nvis::scene {

struct Vec3 {
  double c[3];
  double& operator[](std::size_t i) { return c[i]; }
  double operator[](std::size_t i) const { return c[i]; }
  const double* begin() const { return c; }
  const double* end() const { return c + 3; }
  bool operator==(const Vec3&) const = default;
  // The library's point type (geometry/point.hpp), for the exact layers.
  std::array<double, 3> array() const { return {c[0], c[1], c[2]}; }
};

inline Vec3 operator+(const Vec3& a, const Vec3& b) {
  return {a[0] + b[0], a[1] + b[1], a[2] + b[2]};
}
inline Vec3 operator-(const Vec3& a, const Vec3& b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
inline Vec3 operator-(const Vec3& a) {
  return {-a[0], -a[1], -a[2]};
}
inline Vec3 operator*(double s, const Vec3& a) {
  return {s * a[0], s * a[1], s * a[2]};
}
inline Vec3 operator*(const Vec3& a, const Vec3& b) {
  return {a[0] * b[0], a[1] * b[1], a[2] * b[2]};
}
inline double dot(const Vec3& a, const Vec3& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
inline Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
inline double norm(const Vec3& a) {
  return std::sqrt(dot(a, a));
}
inline Vec3 normalize(const Vec3& a) {
  const double l = norm(a);
  return l > 0 ? (1.0 / l) * a : a;
}
inline bool is_finite(const Vec3& a) {
  return std::isfinite(a[0]) && std::isfinite(a[1]) && std::isfinite(a[2]);
}

}  // namespace nvis::scene
