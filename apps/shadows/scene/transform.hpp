#pragma once
// Affine transforms of mesh vertices: a 4x4 matrix whose last row is
// (0 0 0 1), or the product translate * rotate * scale.
#include <array>
#include <cmath>
#include <numbers>

#include "shadows/scene/vec3.hpp"

namespace nvis::scene {

using Matrix4 = std::array<std::array<double, 4>, 4>;

inline Matrix4 identity4() {
  Matrix4 m{};
  for (int i = 0; i < 4; ++i) m[i][i] = 1.0;
  return m;
}

inline Matrix4 operator*(const Matrix4& a, const Matrix4& b) {
  Matrix4 m{};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      for (int k = 0; k < 4; ++k) m[i][j] += a[i][k] * b[k][j];
  return m;
}

inline Matrix4 translation(const Vec3& t) {
  Matrix4 m = identity4();
  for (int i = 0; i < 3; ++i) m[i][3] = t[i];
  return m;
}

inline Matrix4 scaling(const Vec3& s) {
  Matrix4 m = identity4();
  for (int i = 0; i < 3; ++i) m[i][i] = s[i];
  return m;
}

// Rodrigues' rotation about a unit axis, right-handed, angle in degrees.
inline Matrix4 rotation(const Vec3& axis, double degrees) {
  const Vec3 u = normalize(axis);
  const double a = degrees * std::numbers::pi / 180.0, c = std::cos(a), s = std::sin(a), t = 1 - c;
  Matrix4 m = identity4();
  m[0] = {t * u[0] * u[0] + c, t * u[0] * u[1] - s * u[2], t * u[0] * u[2] + s * u[1], 0};
  m[1] = {t * u[0] * u[1] + s * u[2], t * u[1] * u[1] + c, t * u[1] * u[2] - s * u[0], 0};
  m[2] = {t * u[0] * u[2] - s * u[1], t * u[1] * u[2] + s * u[0], t * u[2] * u[2] + c, 0};
  return m;
}

inline bool is_affine(const Matrix4& m) {
  return m[3][0] == 0 && m[3][1] == 0 && m[3][2] == 0 && m[3][3] == 1;
}

inline bool is_identity(const Matrix4& m) {
  return m == identity4();
}

// The identity leaves the input doubles untouched (no 0*x+1*y rounding), so
// exactly planar faces stay exactly planar.
inline Vec3 apply(const Matrix4& m, const Vec3& p) {
  if (is_identity(m)) return p;
  Vec3 q;
  for (int i = 0; i < 3; ++i) q[i] = m[i][0] * p[0] + m[i][1] * p[1] + m[i][2] * p[2] + m[i][3];
  return q;
}

}  // namespace nvis::scene
