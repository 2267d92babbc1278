#include <gtest/gtest.h>

#include <cmath>

#include "device/SimulatedTracker.h"
#include "formats/TimelineFile.h"

namespace osteon::device {
namespace {

const char* kTimeline = R"({"osteon_timeline": 1, "keys": [
  {"t": 0.0, "stylus": {"position_mm": [0, 0, 300]}, "head": {"position_mm": [0, 0, 600]}},
  {"t": 2.0, "stylus": {"position_mm": [20, -10, 260], "rotation": [[0, -1, 0], [1, 0, 0], [0, 0, 1]]},
   "head": {"position_mm": [40, 0, 600]}, "big_button": 1.0, "small_button": true},
  {"t": 3.0, "stylus": {"position_mm": [20, -10, 260]}, "big_button": 0.0}]})";

std::vector<TimelineKey> timeline() {
  auto keys = formats::parseTimeline(kTimeline, "t.json");
  EXPECT_TRUE(keys) << keys.error().message;
  return keys ? *keys : std::vector<TimelineKey>{};
}

TEST(SimulatedTracker, InterpolatesPosesAndPressureBetweenKeys) {
  SimulatedTracker tracker(timeline(), 10.0);  // t = 0 plays at the caller's 10 s
  EXPECT_FALSE(tracker.poll(9.5).connected);
  const DeviceState mid = tracker.poll(11.0);
  ASSERT_TRUE(mid.connected);
  ASSERT_TRUE(mid.stylus);
  EXPECT_NEAR(mid.stylus->translation_mm[0], 10, 1e-12);
  EXPECT_NEAR(mid.stylus->translation_mm[2], 280, 1e-12);
  EXPECT_NEAR(mid.big_button, 0.5, 1e-12);
  EXPECT_FALSE(mid.small_button);  // buttons switch at the key, not before
  // Halfway along the 90° turn about z: 45°.
  EXPECT_NEAR(mid.stylus->rotation[0][0], std::cos(M_PI / 4), 1e-12);
  EXPECT_NEAR(mid.stylus->rotation[1][0], std::sin(M_PI / 4), 1e-12);
  ASSERT_TRUE(mid.head);
  EXPECT_NEAR(mid.head->translation_mm[0], 20, 1e-12);

  const DeviceState at_key = tracker.poll(12.0);
  EXPECT_TRUE(at_key.small_button);
  EXPECT_NEAR(at_key.big_button, 1, 1e-12);
  // The last key names no head: from it on the head is not tracked; the device is.
  const DeviceState after = tracker.poll(20.0);
  EXPECT_TRUE(after.connected);
  EXPECT_FALSE(after.head);
  EXPECT_EQ(after.big_button, 0);
  EXPECT_EQ(after.stylus->translation_mm, (Vec3{20, -10, 260}));
}

TEST(SimulatedTracker, AHalfTurnIsInterpolatedToo) {
  const Mat3 half_turn = {{{-1, 0, 0}, {0, -1, 0}, {0, 0, 1}}};  // 180° about z
  std::vector<TimelineKey> keys(2);
  keys[0].stylus = Pose{};
  keys[1].t_s = 1;
  keys[1].stylus = Pose{half_turn, {0, 0, 0}};
  SimulatedTracker tracker(keys);
  const Mat3 r = tracker.poll(0.5).stylus->rotation;
  EXPECT_NEAR(std::abs(r[0][1]), 1, 1e-9);  // 90° about ±z
  EXPECT_NEAR(r[2][2], 1, 1e-9);
}

}  // namespace
}  // namespace osteon::device
