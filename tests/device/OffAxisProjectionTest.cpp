// The generalized perspective projection against frusta computed by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "device/OffAxisProjection.h"

namespace osteon::device {
namespace {

// A 400 × 300 mm monitor centred at the origin in the x-y plane, facing +z.
const ScreenRect kMonitor{{-200, -150, 0}, {200, -150, 0}, {-200, 150, 0}};

void expectFrustum(const Frustum& f, double l, double r, double b, double t) {
  EXPECT_NEAR(f.left, l, 1e-9);
  EXPECT_NEAR(f.right, r, 1e-9);
  EXPECT_NEAR(f.bottom, b, 1e-9);
  EXPECT_NEAR(f.top, t, 1e-9);
}

TEST(OffAxisProjection, ACentredHeadGetsTheSymmetricFrustum) {
  const OffAxisView v = offAxisView(kMonitor, {0, 0, 600}, 100, 5000);
  // The screen's half-width 200 at 600 mm, scaled to the near plane at 100 mm.
  expectFrustum(v.frustum, -200.0 / 6, 200.0 / 6, -150.0 / 6, 150.0 / 6);
  EXPECT_EQ(v.frustum.near_mm, 100);
  EXPECT_EQ(v.frustum.far_mm, 5000);
  EXPECT_EQ(v.rotation, kIdentity3);  // the monitor's axes are display space's
}

TEST(OffAxisProjection, AnOffCentreHeadShiftsTheFrustumAgainstItsMove) {
  const OffAxisView v = offAxisView(kMonitor, {100, 50, 500}, 50, 5000);
  // Corners seen from the eye: x from −300 to 100, y from −200 to 100, at 500 mm.
  expectFrustum(v.frustum, -300.0 / 10, 100.0 / 10, -200.0 / 10, 100.0 / 10);
  // A point on the screen projects where it is: the screen's centre is 100 mm left
  // and 50 mm below the eye.
  const Vec3 centre = v.toEye({0, 0, 0});
  EXPECT_NEAR(centre[0], -100, 1e-9);
  EXPECT_NEAR(centre[1], -50, 1e-9);
  EXPECT_NEAR(centre[2], -500, 1e-9);
}

TEST(OffAxisProjection, ARotatedScreenViewedAlongItsNormalIsSymmetric) {
  // The monitor turned 30° about the vertical axis, its centre at (0, 0, -100).
  const double a = 30 * M_PI / 180;
  const Vec3 right{std::cos(a), 0, -std::sin(a)}, up{0, 1, 0}, normal = cross(right, up), centre{0, 0, -100};
  const ScreenRect turned{centre - 200.0 * right - 150.0 * up, centre + 200.0 * right - 150.0 * up,
                          centre - 200.0 * right + 150.0 * up};
  const Vec3 eye = centre + 800.0 * normal;
  const OffAxisView v = offAxisView(turned, eye, 80, 5000);
  expectFrustum(v.frustum, -20, 20, -15, 15);  // 200 and 150 at 800 mm, near 80
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(v.rotation[0][i], right[i], 1e-12);
    EXPECT_NEAR(v.rotation[2][i], normal[i], 1e-12);
  }
  EXPECT_NEAR(distanceToScreen(turned, eye), 800, 1e-9);
}

TEST(OffAxisProjection, ACaveSideWallAtNinetyDegreesLooksAlongMinusX) {
  // A 3 m CAVE: the left wall lies in the plane x = −1500 and faces +x (inwards).
  const ScreenRect left_wall{{-1500, -1500, 1500}, {-1500, -1500, -1500}, {-1500, 1500, 1500}};
  const OffAxisView centred = offAxisView(left_wall, {0, 0, 0}, 100, 10000);
  expectFrustum(centred.frustum, -100, 100, -100, 100);
  const Vec3 forward = centred.toEye({-1500, 0, 0});  // the wall's centre is straight ahead
  EXPECT_NEAR(forward[0], 0, 1e-9);
  EXPECT_NEAR(forward[1], 0, 1e-9);
  EXPECT_NEAR(forward[2], -1500, 1e-9);
  // 500 mm nearer the front wall (−z), more of this wall lies on the eye's left.
  const OffAxisView walked = offAxisView(left_wall, {0, 0, -500}, 100, 10000);
  expectFrustum(walked.frustum, -2000.0 / 15, 1000.0 / 15, -100, 100);
}

TEST(OffAxisProjection, EyesSitHalfTheInterpupillaryDistanceEitherSide) {
  const double a = M_PI / 2;  // the head turned 90° about +y: its right axis is −z
  const Mat3 turned = {{{std::cos(a), 0, std::sin(a)}, {0, 1, 0}, {-std::sin(a), 0, std::cos(a)}}};
  const EyePair eyes = eyesOf({10, 20, 600}, turned, 64);
  EXPECT_NEAR(eyes.left_mm[2], 632, 1e-9);
  EXPECT_NEAR(eyes.right_mm[2], 568, 1e-9);
  EXPECT_NEAR(eyes.left_mm[0], 10, 1e-9);
  const EyePair level = eyesOf({0, 0, 600}, kIdentity3, 64);
  EXPECT_NEAR(level.left_mm[0], -32, 1e-12);
  EXPECT_NEAR(level.right_mm[0], 32, 1e-12);
}

}  // namespace
}  // namespace osteon::device
