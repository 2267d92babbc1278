#include <gtest/gtest.h>

#include <cmath>

#include "common/Pose.h"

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

}  // namespace
}  // namespace osteon
