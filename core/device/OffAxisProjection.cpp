#include "device/OffAxisProjection.h"

namespace osteon::device {
namespace {

struct ScreenBasis {
  Vec3 right, up, normal;
};

ScreenBasis basisOf(const ScreenRect& s) {
  const Vec3 right = normalized(s.lower_right - s.lower_left);
  const Vec3 up = normalized(s.upper_left - s.lower_left);
  return {right, up, normalized(cross(right, up))};
}

}  // namespace

double distanceToScreen(const ScreenRect& screen, const Vec3& eye_mm) {
  return dot(basisOf(screen).normal, eye_mm - screen.lower_left);
}

OffAxisView offAxisView(const ScreenRect& screen, const Vec3& eye_mm, double near_mm, double far_mm) {
  const ScreenBasis b = basisOf(screen);
  // From the eye to the corners; the distance to the plane scales them to the near plane.
  const Vec3 to_ll = screen.lower_left - eye_mm, to_lr = screen.lower_right - eye_mm,
             to_ul = screen.upper_left - eye_mm;
  const double distance = -dot(to_ll, b.normal);
  const double scale = near_mm / distance;
  OffAxisView view;
  view.rotation = {b.right, b.up, b.normal};
  view.eye_mm = eye_mm;
  view.frustum = {dot(b.right, to_ll) * scale,
                  dot(b.right, to_lr) * scale,
                  dot(b.up, to_ll) * scale,
                  dot(b.up, to_ul) * scale,
                  near_mm,
                  far_mm};
  return view;
}

EyePair eyesOf(const Vec3& head_mm, const Mat3& head_rotation, double interpupillary_mm) {
  const Vec3 right = column(head_rotation, 0);  // the head's own x axis in display space
  const double half = interpupillary_mm / 2;
  return {head_mm - half * right, head_mm + half * right};
}

}  // namespace osteon::device
