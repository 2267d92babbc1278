#include <gtest/gtest.h>

#include <cmath>

#include "device/SimulatedTracker.h"

namespace osteon::device {
namespace {

const char* kTimeline = R"({"osteon_timeline": 1, "keys": [
  {"t": 0.0, "stylus": {"position_mm": [0, 0, 300]}, "head": {"position_mm": [0, 0, 600]}},
  {"t": 2.0, "stylus": {"position_mm": [20, -10, 260], "rotation": [[0, -1, 0], [1, 0, 0], [0, 0, 1]]},
   "head": {"position_mm": [40, 0, 600]}, "big_button": 1.0, "small_button": true},
  {"t": 3.0, "stylus": {"position_mm": [20, -10, 260]}, "big_button": 0.0}]})";

std::vector<TimelineKey> timeline() {
  auto keys = parseTimeline(kTimeline, "t.json");
  EXPECT_TRUE(keys) << keys.error().message;
  return keys ? *keys : std::vector<TimelineKey>{};
}

TEST(SimulatedTracker, InterpolatesPosesAndPressureBetweenKeys) {
  SimulatedTracker tracker(timeline(), 10.0);  // t = 0 plays at the caller's 10 s
  EXPECT_FALSE(tracker.poll(9.5).connected);
  const DeviceState mid = tracker.poll(11.0);
  ASSERT_TRUE(mid.connected);
  ASSERT_TRUE(mid.stylus);
  EXPECT_NEAR(mid.stylus->position_mm[0], 10, 1e-12);
  EXPECT_NEAR(mid.stylus->position_mm[2], 280, 1e-12);
  EXPECT_NEAR(mid.big_button, 0.5, 1e-12);
  EXPECT_FALSE(mid.small_button);  // buttons switch at the key, not before
  // Halfway along the 90° turn about z: 45°.
  EXPECT_NEAR(mid.stylus->rotation[0][0], std::cos(M_PI / 4), 1e-12);
  EXPECT_NEAR(mid.stylus->rotation[1][0], std::sin(M_PI / 4), 1e-12);
  ASSERT_TRUE(mid.head);
  EXPECT_NEAR(mid.head->position_mm[0], 20, 1e-12);

  const DeviceState at_key = tracker.poll(12.0);
  EXPECT_TRUE(at_key.small_button);
  EXPECT_NEAR(at_key.big_button, 1, 1e-12);
  // The last key names no head: from it on the head is not tracked; the device is.
  const DeviceState after = tracker.poll(20.0);
  EXPECT_TRUE(after.connected);
  EXPECT_FALSE(after.head);
  EXPECT_EQ(after.big_button, 0);
  EXPECT_EQ(after.stylus->position_mm, (Vec3{20, -10, 260}));
}

TEST(SimulatedTracker, AHalfTurnIsInterpolatedToo) {
  const Mat3 half_turn = {{{-1, 0, 0}, {0, -1, 0}, {0, 0, 1}}};  // 180° about z
  std::vector<TimelineKey> keys(2);
  keys[0].stylus = TrackedPose{};
  keys[1].t_s = 1;
  keys[1].stylus = TrackedPose{{0, 0, 0}, half_turn};
  SimulatedTracker tracker(keys);
  const Mat3 r = tracker.poll(0.5).stylus->rotation;
  EXPECT_NEAR(std::abs(r[0][1]), 1, 1e-9);  // 90° about ±z
  EXPECT_NEAR(r[2][2], 1, 1e-9);
}

TEST(SimulatedTracker, BadTimelinesAreRefusedNamingTheKey) {
  const std::pair<const char*, const char*> cases[] = {
      {"[", "not valid JSON"},
      {R"({"keys": []})", "not an Osteon timeline"},
      {R"({"osteon_timeline": 1, "keys": [{"stylus": {"position_mm": [0, 0, 0]}}]})", "key 1 has no time"},
      {R"({"osteon_timeline": 1, "keys": [{"t": 1}, {"t": 1}]})", "key 2: times must increase"},
      {R"({"osteon_timeline": 1, "keys": [{"t": 0, "stylus": {"position_mm": [0, 0]}}]})", "key 1 stylus: position_mm"},
      {R"({"osteon_timeline": 1, "keys": [{"t": 0, "head": {"position_mm": [0, 0, 0], "rotation": [[2,0,0],[0,1,0],[0,0,1]]}}]})",
       "key 1 head: rotation is not a rotation"},
      {R"({"osteon_timeline": 1, "keys": [{"t": 0, "big_button": 1.5}]})", "within 0"},
      {R"({"osteon_timeline": 1, "keys": [{"t": 0, "small_button": 1}]})", "small_button is not true or false"},
  };
  for (const auto& [text, why] : cases) {
    auto keys = parseTimeline(text, "bad.json");
    ASSERT_FALSE(keys) << text;
    EXPECT_NE(keys.error().message.find("bad.json"), std::string::npos) << keys.error().message;
    EXPECT_NE(keys.error().message.find(why), std::string::npos) << keys.error().message;
  }
}

TEST(TrackerCalibration, MapsTrackerPosesIntoDisplaySpace) {
  // The tracker's origin 1 m above the display's, turned 90° about z.
  const Pose tracker_to_display{{{{0, -1, 0}, {1, 0, 0}, {0, 0, 1}}}, {0, 1000, 0}};
  const TrackedPose p = calibrated(tracker_to_display, {{100, 0, 0}, kIdentity3});
  EXPECT_EQ(p.position_mm, (Vec3{0, 1100, 0}));
  EXPECT_EQ(column(p.rotation, 0), (Vec3{0, 1, 0}));
}

}  // namespace
}  // namespace osteon::device
