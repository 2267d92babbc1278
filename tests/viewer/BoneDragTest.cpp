#include <gtest/gtest.h>

#include <cmath>

#include "BoneDrag.h"
#include "ViewerFixtures.h"

namespace osteon::viewer {
namespace {

void expectNear(const Vec3& a, const Vec3& b, double tolerance) {
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(a[i], b[i], tolerance) << "component " << i;
}

TEST(BoneDrag, CameraAxesOfTheAnteriorViewArePatientLeftHeadAndFront) {
  const CameraAxes axes = cameraAxes(test::frameOf(*test::anteriorCamera()));
  expectNear(axes.right, {1, 0, 0}, 1e-12);
  expectNear(axes.up, {0, 0, 1}, 1e-12);
  expectNear(axes.back, {0, -1, 0}, 1e-12);
}

TEST(BoneDrag, TheGrabbedPointFollowsTheCursorAtItsDepth) {
  const CameraFrame camera = test::frameOf(*test::anteriorCamera());
  const Pose start{axisAngleRotation({0, 0, 1}, 0.3), {2, 3, 4}};
  const Vec3 anchor{-15, -10, 5};
  const Vec3 from = projectToNdc(anchor, camera);
  const Pose moved = translatedInViewPlane(start, anchor, from[0], from[1], 0.25, -0.4, camera);
  const Vec3 anchor_after = anchor + (moved.translation_mm - start.translation_mm);
  const Vec3 to = projectToNdc(anchor_after, camera);
  EXPECT_NEAR(to[0], 0.25, 1e-9);
  EXPECT_NEAR(to[1], -0.4, 1e-9);
  EXPECT_NEAR(to[2], from[2], 1e-9);              // same depth
  EXPECT_NEAR(anchor_after[1], anchor[1], 1e-9);  // parallel to the screen: y stays
  EXPECT_EQ(moved.rotation, start.rotation);
}

TEST(BoneDrag, AlongTheViewMovesTowardsTheEyeByExactlyThatMuch) {
  const CameraFrame camera = test::frameOf(*test::anteriorCamera());
  const Pose moved = translatedAlongView({kIdentity3, {1, 2, 3}}, 7.5, camera);
  expectNear(moved.translation_mm, {1, 2 - 7.5, 3}, 1e-12);
}

TEST(BoneDrag, RotationKeepsTheCentreAndTurnsByTheAngle) {
  const Vec3 centre{10, 20, 30}, local_point{13, 20, 30};
  const Pose start{kIdentity3, {0, 0, 0}};
  const Pose turned = rotatedAbout(start, centre, {0, 0, 1}, 90);
  expectNear(turned.apply(centre), centre, 1e-12);
  expectNear(turned.apply(local_point), {10, 23, 30}, 1e-12);  // +x turned to +y about +z
}

TEST(BoneDrag, DraggingRightTurnsTheFrontOfTheBoneToTheRight) {
  const CameraFrame camera = test::frameOf(*test::anteriorCamera());
  const Vec3 centre{0, 0, 0}, front{0, -10, 0};                        // the side facing the eye
  const Pose turned = rotatedByDrag({}, centre, 0.5, 0, 180, camera);  // half a window: 90°
  expectNear(turned.apply(front), {10, 0, 0}, 1e-9);
  const Pose tilted = rotatedByDrag({}, centre, 0, 0.5, 180, camera);
  expectNear(tilted.apply(front), {0, 0, 10}, 1e-9);  // dragging up turns the front up
}

}  // namespace
}  // namespace osteon::viewer
