#include <gtest/gtest.h>

#include <cmath>

#include "common/Pose.h"
#include "common/PoseBlend.h"

namespace osteon {
namespace {

TEST(Pose, ComposingAppliesTheInnerPoseFirst) {
  // A tracker 1 m above the display origin, turned 90° about z, sees a body at x = 100.
  const Pose tracker_to_display{axisAngleRotation({0, 0, 1}, M_PI / 2), {0, 1000, 0}};
  const Pose body_in_tracker{kIdentity3, {100, 0, 0}};
  const Pose body = tracker_to_display * body_in_tracker;
  EXPECT_NEAR(body.translation_mm[0], 0, 1e-12);
  EXPECT_NEAR(body.translation_mm[1], 1100, 1e-12);
  const Vec3 p{1, 2, 3}, direct = tracker_to_display.apply(body_in_tracker.apply(p)), composed = body.apply(p);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(direct[i], composed[i], 1e-12);
}

TEST(Pose, ProperRotationsAreTold) {
  EXPECT_TRUE(isRotation(axisAngleRotation({1, 2, 3}, 0.7)));
  EXPECT_FALSE(isRotation({{{-1, 0, 0}, {0, 1, 0}, {0, 0, 1}}}));  // a mirror
  EXPECT_FALSE(isRotation({{{1.01, 0, 0}, {0, 1, 0}, {0, 0, 1}}}));
}

void expectSameRotation(const Mat3& a, const Mat3& b) {
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(a[r][c], b[r][c], 1e-9) << r << "," << c;
}

TEST(PoseBlend, GoesFromOnePoseToTheOtherAlongTheShortestTurn) {
  const Vec3 axis{1, 2, 3};
  const Pose from{axisAngleRotation(axis, 0.2), {0, 0, 600}}, to{axisAngleRotation(axis, 1.4), {100, -50, 650}};
  expectSameRotation(blendPoses(from, to, 0).rotation, from.rotation);
  expectSameRotation(blendPoses(from, to, 1).rotation, to.rotation);
  const Pose half = blendPoses(from, to, 0.5);
  expectSameRotation(half.rotation, axisAngleRotation(axis, 0.8));
  EXPECT_EQ(half.translation_mm, (Vec3{50, -25, 625}));
  EXPECT_TRUE(isRotation(blendPoses(from, to, 0.37).rotation));
}

TEST(PoseBlend, AHalfTurnIsBlendedAboutItsOwnAxis) {
  for (const Vec3& axis : {Vec3{0, 0, 1}, Vec3{1, 0, 0}, Vec3{1, -1, 2}}) {
    const Pose to{axisAngleRotation(axis, M_PI), {0, 0, 0}};
    // Either way about the axis is as short; each half is a quarter turn about it.
    const Mat3 half = blendPoses(Pose{}, to, 0.5).rotation;
    EXPECT_NEAR(rotationAngle(half), M_PI / 2, 1e-9);
    expectSameRotation(half * half, to.rotation);
    expectSameRotation(blendPoses(Pose{}, to, 1).rotation, to.rotation);
  }
}

TEST(PoseBlend, SmoothStepStartsAndEndsFlat) {
  EXPECT_EQ(smoothStep(-1), 0);
  EXPECT_EQ(smoothStep(0), 0);
  EXPECT_EQ(smoothStep(0.5), 0.5);
  EXPECT_EQ(smoothStep(1), 1);
  EXPECT_EQ(smoothStep(2), 1);
  EXPECT_LT(smoothStep(0.01), 0.001);
}

}  // namespace
}  // namespace osteon
