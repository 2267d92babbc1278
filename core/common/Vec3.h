#pragma once
// Small fixed-size vector math for positions in LPS millimetres and voxel indices.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

namespace osteon {

using Vec3 = std::array<double, 3>;
using Index3 = std::array<int64_t, 3>;
// Row-major 3×3 matrix; as an image direction its columns are the unit vectors
// of the i, j, k voxel axes in LPS.
using Mat3 = std::array<std::array<double, 3>, 3>;

inline constexpr Mat3 kIdentity3 = {{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};

inline Vec3 operator+(const Vec3& a, const Vec3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
inline Vec3 operator-(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline Vec3 operator*(double s, const Vec3& a) { return {s * a[0], s * a[1], s * a[2]}; }
inline double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
inline double norm(const Vec3& a) { return std::sqrt(dot(a, a)); }
inline Vec3 normalized(const Vec3& a) {
  const double n = norm(a);
  return n > 0 ? (1.0 / n) * a : a;
}

inline Vec3 operator*(const Mat3& m, const Vec3& v) { return {dot(m[0], v), dot(m[1], v), dot(m[2], v)}; }
inline Mat3 transposed(const Mat3& m) {
  Mat3 t{};
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) t[r][c] = m[c][r];
  return t;
}
inline Vec3 column(const Mat3& m, int c) { return {m[0][c], m[1][c], m[2][c]}; }
inline Mat3 operator*(const Mat3& a, const Mat3& b) {
  Mat3 m{};
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) m[r][c] = a[r][0] * b[0][c] + a[r][1] * b[1][c] + a[r][2] * b[2][c];
  return m;
}
// Whether m is a proper rotation: orthonormal with determinant +1, to `tolerance`.
inline bool isRotation(const Mat3& m, double tolerance = 1e-6) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (std::abs(dot(m[i], m[j]) - (i == j ? 1.0 : 0.0)) > tolerance) return false;
  return std::abs(dot(m[0], cross(m[1], m[2])) - 1.0) < tolerance;
}
// The right-handed rotation by `radians` about `axis` (any length but zero).
inline Mat3 axisAngleRotation(const Vec3& axis, double radians) {
  const Vec3 u = normalized(axis);
  const double c = std::cos(radians), s = std::sin(radians), t = 1 - c;
  return {{{t * u[0] * u[0] + c, t * u[0] * u[1] - s * u[2], t * u[0] * u[2] + s * u[1]},
           {t * u[0] * u[1] + s * u[2], t * u[1] * u[1] + c, t * u[1] * u[2] - s * u[0]},
           {t * u[0] * u[2] - s * u[1], t * u[1] * u[2] + s * u[0], t * u[2] * u[2] + c}}};
}
// The angle a rotation turns by, 0 … π radians (from its trace).
inline double rotationAngle(const Mat3& r) {
  return std::acos(std::clamp((r[0][0] + r[1][1] + r[2][2] - 1) / 2, -1.0, 1.0));
}

}  // namespace osteon
