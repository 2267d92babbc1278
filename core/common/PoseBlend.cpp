#include "common/PoseBlend.h"

#include <algorithm>
#include <cmath>

namespace osteon {
namespace {

// The unit axis of rotation `r` (angle `angle`, 0 < angle ≤ π).
Vec3 rotationAxis(const Mat3& r, double angle) {
  const Vec3 skew{r[2][1] - r[1][2], r[0][2] - r[2][0], r[1][0] - r[0][1]};
  if (angle < M_PI - 1e-3) return normalized(skew);
  // Near a half turn the skew part vanishes: r ≈ 2uuᵀ − I, so the axis is the
  // largest column of r + I, its sign taken from the skew part where it has one.
  int best = 0;
  for (int i = 1; i < 3; ++i)
    if (r[i][i] > r[best][best]) best = i;
  Vec3 u = normalized(Vec3{r[0][best] + (best == 0), r[1][best] + (best == 1), r[2][best] + (best == 2)});
  if (dot(u, skew) < 0) u = -1.0 * u;
  return u;
}

}  // namespace

double smoothStep(double t) {
  t = std::clamp(t, 0.0, 1.0);
  return t * t * (3 - 2 * t);
}

Pose blendPoses(const Pose& from, const Pose& to, double t) {
  Pose out;
  out.translation_mm = from.translation_mm + t * (to.translation_mm - from.translation_mm);
  const Mat3 turn = transposed(from.rotation) * to.rotation;  // from's frame → to's
  // The angle from both its sine and cosine: acos of the trace alone loses half the
  // digits near a half turn.
  const Vec3 skew{turn[2][1] - turn[1][2], turn[0][2] - turn[2][0], turn[1][0] - turn[0][1]};
  const double angle = std::atan2(norm(skew) / 2, (turn[0][0] + turn[1][1] + turn[2][2] - 1) / 2);
  out.rotation = angle < 1e-9 ? from.rotation : from.rotation * axisAngleRotation(rotationAxis(turn, angle), t * angle);
  return out;
}

}  // namespace osteon
