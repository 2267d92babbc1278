#pragma once
// Signed distance functions in millimetres: negative inside, zero on the surface.
// Ellipsoid and ellipse distances are the usual first-order approximations, exact
// on the surface and close to it, which is where the phantom needs them.

#include <algorithm>
#include <cmath>

#include "common/Vec3.h"

namespace osteon::phantom::sdf {

inline double sphere(const Vec3& p, const Vec3& centre, double radius) { return norm(p - centre) - radius; }

inline double ellipsoid(const Vec3& p, const Vec3& centre, const Vec3& radii) {
  const Vec3 q = p - centre;
  const Vec3 a{q[0] / radii[0], q[1] / radii[1], q[2] / radii[2]};
  const Vec3 b{a[0] / radii[0], a[1] / radii[1], a[2] / radii[2]};
  const double k0 = norm(a), k1 = norm(b);
  if (k1 < 1e-12) return -std::min({radii[0], radii[1], radii[2]});
  return k0 * (k0 - 1.0) / k1;
}

// 2D ellipse in the xy plane around (cx, cy).
inline double ellipse(double x, double y, double cx, double cy, double rx, double ry) {
  const double ax = (x - cx) / rx, ay = (y - cy) / ry;
  const double bx = ax / rx, by = ay / ry;
  const double k0 = std::hypot(ax, ay), k1 = std::hypot(bx, by);
  if (k1 < 1e-12) return -std::min(rx, ry);
  return k0 * (k0 - 1.0) / k1;
}

// Segment a–b swept by a sphere of `radius`.
inline double capsule(const Vec3& p, const Vec3& a, const Vec3& b, double radius) {
  const Vec3 ab = b - a, ap = p - a;
  const double t = std::clamp(dot(ap, ab) / dot(ab, ab), 0.0, 1.0);
  return norm(ap - t * ab) - radius;
}

// An elliptic cylinder along z, between z_low and z_high, its edges rounded by `round`.
inline double roundedEllipticCylinder(const Vec3& p, double cx, double cy, double rx, double ry, double z_low,
                                      double z_high, double round) {
  const double d_xy = ellipse(p[0], p[1], cx, cy, rx - round, ry - round);
  const double half = 0.5 * (z_high - z_low) - round;
  const double d_z = std::abs(p[2] - 0.5 * (z_low + z_high)) - half;
  const double outside = std::hypot(std::max(d_xy, 0.0), std::max(d_z, 0.0));
  return std::min(std::max(d_xy, d_z), 0.0) + outside - round;
}

// Polynomial smooth union with blend radius k (mm).
inline double smoothUnion(double a, double b, double k) {
  const double h = std::max(k - std::abs(a - b), 0.0) / k;
  return std::min(a, b) - h * h * k * 0.25;
}

inline double smoothstep(double edge0, double edge1, double x) {
  const double t = std::clamp((x - edge0) / (edge1 - edge0), 0.0, 1.0);
  return t * t * (3 - 2 * t);
}

}  // namespace osteon::phantom::sdf
