// The desktop back-end's geometry, without OSG: where the stylus is for a cursor.
#include "device/DesktopTracker.h"

#include <gtest/gtest.h>

namespace osteon::device {
namespace {

DisplayConfig monitor() {
  DisplayConfig c = singleScreenDisplay(520, 320, 600, 64, 1280, 800);
  c.tracker.stylus_depth_mm = 100;
  return c;
}

TEST(DesktopTracker, TheStylusTipStaysUnderTheCursorSeenFromTheHead) {
  DesktopTracker tracker(monitor());
  tracker.moveTo(0.5, -0.25);
  const DeviceState s = tracker.poll(3.0);
  ASSERT_TRUE(s.connected);
  ASSERT_TRUE(s.stylus && s.head);
  EXPECT_EQ(s.head->translation_mm, (Vec3{0, 0, 600}));
  const Vec3 tip = s.stylus->translation_mm;
  EXPECT_EQ(tip[2], 100);
  // The ray from the head through the tip meets the screen (z = 0) at the cursor:
  // x = 0.5 · 260 mm, y = −0.25 · 160 mm.
  const Vec3 head = s.head->translation_mm, d = tip - head;
  const double k = -head[2] / d[2];
  EXPECT_NEAR(head[0] + k * d[0], 130, 1e-9);
  EXPECT_NEAR(head[1] + k * d[1], -40, 1e-9);
  // It points away from the eye (its −z axis along head → tip), so its ray meets
  // what lies under the cursor, and it is a proper rotation.
  const Mat3& r = s.stylus->rotation;
  EXPECT_TRUE(isRotation(r));
  const Vec3 minus_z{-r[0][2], -r[1][2], -r[2][2]}, along = normalized(d);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(minus_z[i], along[i], 1e-12);
  EXPECT_NEAR(r[1][0], 0, 1e-12);  // its x axis level with the screen's rows
}

TEST(DesktopTracker, OnAWallAwayFromTheOriginTheTipStaysOnTheRayThroughTheCursor) {
  // A CAVE's front wall: 3000 × 2250 mm at z = −1125, its lower edge on the floor;
  // the head 1650 mm up in the middle.
  DisplayConfig cave = singleScreenDisplay(3000, 2250, 1125, 64, 800, 600);
  cave.screens[0].corners = {{-1500, 0, -1125}, {1500, 0, -1125}, {-1500, 2250, -1125}};
  cave.head_mm = {0, 1650, 0};
  cave.tracker.stylus_depth_mm = 500;
  DesktopTracker tracker(cave);
  tracker.moveTo(-0.5, 0.5);  // a quarter from the left, three quarters up: (−750, 1687.5) on the wall
  const Vec3 tip = tracker.poll(0).stylus->translation_mm;
  EXPECT_NEAR(tip[2], -1125 + 500, 1e-9);  // 500 mm in front of the wall
  const Vec3 d = tip - cave.head_mm;
  const double k = -1125 / d[2];
  EXPECT_NEAR(k * d[0], -750, 1e-9);
  EXPECT_NEAR(1650 + k * d[1], 1687.5, 1e-9);
}

TEST(DesktopTracker, WithTheCursorCentredTheStylusPointsStraightIntoTheScreen) {
  DesktopTracker tracker(monitor());
  EXPECT_EQ(tracker.poll(0).stylus->rotation, kIdentity3);
}

}  // namespace
}  // namespace osteon::device
