#pragma once
// Head-tracked, off-axis projection for a physical screen: the generalized
// perspective projection (R. Kooima, 2008). Given the screen's corners and an eye
// position, both in one frame (display space, mm), it gives the eye's view
// rotation and the asymmetric frustum that makes the image correct for that eye.
// No OSG types: the app turns these into osg::Matrix.

#include "common/Vec3.h"

namespace osteon::device {

// A rectangular screen by three corners, display space mm, as seen from in front.
struct ScreenRect {
  Vec3 lower_left{0, 0, 0};
  Vec3 lower_right{0, 0, 0};
  Vec3 upper_left{0, 0, 0};
};

// glFrustum's six values: the near-plane rectangle (left < right, bottom < top)
// at distance near_mm, and the far plane.
struct Frustum {
  double left = 0, right = 0, bottom = 0, top = 0, near_mm = 0, far_mm = 0;
};

struct OffAxisView {
  // Rows: the screen's right, up and normal (towards the viewer) in display space;
  // as a matrix it turns display-space directions into eye space.
  Mat3 rotation = kIdentity3;
  Vec3 eye_mm{0, 0, 0};
  Frustum frustum;

  // Display space → eye space: rotation · (p − eye).
  Vec3 toEye(const Vec3& p) const { return rotation * (p - eye_mm); }
};

// The view of `screen` from `eye`. The eye must be in front of the screen (on the
// side its normal, right × up, points to); callers check with distanceToScreen.
OffAxisView offAxisView(const ScreenRect& screen, const Vec3& eye_mm, double near_mm, double far_mm);

// Signed distance from the eye to the screen's plane, positive in front.
double distanceToScreen(const ScreenRect& screen, const Vec3& eye_mm);

// The two eyes of a head: half the interpupillary distance either side of the
// head's position along its right axis (display space).
struct EyePair {
  Vec3 left_mm, right_mm;
};
EyePair eyesOf(const Vec3& head_mm, const Mat3& head_rotation, double interpupillary_mm);

}  // namespace osteon::device
