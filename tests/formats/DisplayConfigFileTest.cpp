#include <gtest/gtest.h>

#include <cmath>

#include "formats/DisplayConfigFile.h"

namespace osteon::formats {
namespace {

using device::DisplayConfig;
using device::ScreenRect;

const std::filesystem::path kDisplays = std::filesystem::path(OSTEON_CONFIG_DIR) / "displays";

DisplayConfig shipped(const std::string& name) {
  auto config = readDisplayConfig(kDisplays / name);
  EXPECT_TRUE(config) << config.error().message;
  return config ? *config : DisplayConfig{};
}

Vec3 normalOf(const ScreenRect& s) {
  return normalized(cross(s.lower_right - s.lower_left, s.upper_left - s.lower_left));
}

TEST(DisplayConfigFile, TheDesktopExampleIsOneMonitorWithTheMouseStylus) {
  const DisplayConfig c = shipped("desktop.yaml");
  ASSERT_EQ(c.screens.size(), 1u);
  EXPECT_EQ(c.stereo, device::StereoMode::Mono);
  EXPECT_EQ(c.tracker.type, "desktop");
  EXPECT_EQ(c.tracker.stylus_depth_mm, std::nullopt);
  EXPECT_DOUBLE_EQ(c.stylusDepth(), 150);  // 150 mm in front of the scene's centre, here on the screen
  EXPECT_EQ(c.windows.front().width, 1600);
  EXPECT_EQ(normalOf(c.screens[0].corners), (Vec3{0, 0, 1}));
  EXPECT_DOUBLE_EQ(c.sceneDistance(), 600);  // unset: on the screen's plane
}

TEST(DisplayConfigFile, TheStereoMonitorExampleHasQuadBufferAndACalibratedDTrack) {
  const DisplayConfig c = shipped("stereo-monitor.yaml");
  EXPECT_EQ(c.stereo, device::StereoMode::QuadBuffer);
  EXPECT_EQ(c.tracker.type, "dtrack");
  EXPECT_EQ(c.tracker.port, 5000);
  EXPECT_EQ(c.tracker.tracker_to_display.translation_mm, (Vec3{0, -168, 0}));
  EXPECT_TRUE(c.windows.front().fullscreen);
  EXPECT_DOUBLE_EQ(norm(c.screens[0].corners.lower_right - c.screens[0].corners.lower_left), 598);
}

TEST(DisplayConfigFile, TheCaveExampleHasFourWallsFacingItsInside) {
  const DisplayConfig c = shipped("cave.yaml");
  ASSERT_EQ(c.screens.size(), 4u);
  ASSERT_EQ(c.windows.size(), 1u);
  const Vec3 expected_normals[] = {{0, 0, 1}, {1, 0, 0}, {-1, 0, 0}, {0, 1, 0}};  // front, left, right, floor
  double viewport_x = 0;
  for (size_t s = 0; s < 4; ++s) {
    const ScreenRect& r = c.screens[s].corners;
    const Vec3 n = normalOf(r);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(n[i], expected_normals[s][i], 1e-12) << c.screens[s].name;
    EXPECT_GT(device::distanceToScreen(r, c.head_mm), 1000) << c.screens[s].name;
    EXPECT_EQ(c.screens[s].window, 0u);
    EXPECT_DOUBLE_EQ(c.screens[s].viewport.x, viewport_x);  // side by side across the window
    viewport_x += c.screens[s].viewport.width;
  }
  EXPECT_DOUBLE_EQ(viewport_x, 1);
  // Neighbouring walls share their edges: the front's left edge is the left wall's right edge.
  EXPECT_EQ(c.screens[0].corners.lower_left, c.screens[1].corners.lower_right);
  EXPECT_EQ(c.screens[0].corners.lower_right, c.screens[2].corners.lower_left);
  // DTrack's z-up room turned into display space: tracker z (up) → display y.
  EXPECT_EQ(c.tracker.tracker_to_display.rotation * (Vec3{0, 0, 1}), (Vec3{0, 1, 0}));
  EXPECT_DOUBLE_EQ(c.sceneDistance(), 500);
  // The mouse stylus (--tracker desktop) on a plane 150 mm nearer than the bones:
  // the front wall is 1125 mm from the head, the bones 500 mm.
  EXPECT_DOUBLE_EQ(c.stylusDepth(), 1125 - 500 + 150);
}

TEST(DisplayConfigFile, ASimulatedTimelineIsFoundBesideTheFile) {
  auto c = parseDisplayConfig(R"(osteon_display: 1
tracker: {type: simulated, timeline: moves.timeline.json}
screens: [{lower_left_mm: [-100, -50, 0], lower_right_mm: [100, -50, 0], upper_left_mm: [-100, 50, 0]}]
)",
                              "d.yaml", "/some/folder");
  ASSERT_TRUE(c) << c.error().message;
  EXPECT_EQ(c->tracker.timeline, std::filesystem::path("/some/folder/moves.timeline.json"));
  EXPECT_EQ(c->windows.size(), 1u);  // none listed: one window
}

TEST(DisplayConfigFile, BadConfigsAreRefusedNamingTheFileLineAndKey) {
  const std::string screen =
      "screens: [{lower_left_mm: [-100, -50, 0], lower_right_mm: [100, -50, 0], upper_left_mm: [-100, 50, 0]}]\n";
  const std::pair<std::string, std::string> cases[] = {
      {"osteon_display: [1", "not valid YAML"},
      // Found by fuzz_display_config_yaml: a screen that is a scalar, not a map.
      {"osteon_display: 1\nwindows: [{name: a}, {name: b}]\nscreens:\n  - a wall\n",
       "screens[0]: must be a map of keys"},
      {"stereo: mono\n" + screen, "not an Osteon display config"},
      {"osteon_display: 1\n", "screens: must be a list"},
      {"osteon_display: 1\nstereo: wobble\n" + screen, "bad.yaml:2: stereo: unknown mode 'wobble'"},
      {"osteon_display: 1\nscrens: []\n" + screen, "bad.yaml:2: screns: unknown key"},
      {"osteon_display: 1\ninterpupillary_mm: 120\n" + screen, "interpupillary_mm: must be within 40 … 90"},
      {"osteon_display: 1\nhead_mm: [0, 0]\n" + screen, "head_mm: must be a list of 3 numbers"},
      {"osteon_display: 1\nhead_mm: [0, 0, -600]\n" + screen, "screens[0]: head_mm is not in front of it"},
      {"osteon_display: 1\nscreens: [{lower_left_mm: [0, 0, 0], lower_right_mm: [100, 0, 0], upper_left_mm: [30, 50, "
       "0]}]\n",
       "screens[0]: lower_left → lower_right and lower_left → upper_left are not at a right angle"},
      {"osteon_display: 1\nscreens: [{lower_left_mm: [0, 0, 0], upper_left_mm: [0, 50, 0]}]\n",
       "screens[0].lower_right_mm: must be a list of 3 numbers"},
      {"osteon_display: 1\nscreens: [{lower_left_mm: [-100, -50, 0], lower_right_mm: [100, -50, 0], upper_left_mm: "
       "[-100, 50, 0], "
       "viewport: [0.5, 0, 0.75, 1]}]\n",
       "screens[0]: viewport must lie within its window"},
      {"osteon_display: 1\nwindows: [{name: a}, {name: b}]\n" + screen, "screens[0].window: which window shows it?"},
      {"osteon_display: 1\nwindows: [{name: a}]\nscreens: [{window: c, lower_left_mm: [-100, -50, 0], "
       "lower_right_mm: [100, -50, 0], upper_left_mm: [-100, 50, 0]}]\n",
       "screens[0].window: no window named 'c'"},
      {"osteon_display: 1\nwindows: [{width: 10}]\n" + screen, "windows[0].width: must be a whole number from 64"},
      {"osteon_display: 1\nwindows: [{name: a}, {name: b}]\nscreens: [{window: a, lower_left_mm: [-100, -50, 0], "
       "lower_right_mm: [100, -50, 0], upper_left_mm: [-100, 50, 0]}]\n",
       "windows[1] (b): shows no screen"},
      {"osteon_display: 1\nwindows: [{fullscreen: perhaps}]\n" + screen,
       "windows[0].fullscreen: must be true or false"},
      {"osteon_display: 1\ntracker: {type: vicon}\n" + screen, "tracker.type: unknown tracker 'vicon'"},
      {"osteon_display: 1\ntracker: {type: dtrack, port: 70000}\n" + screen,
       "tracker.port: must be a whole number from 1 to 65535"},
      {"osteon_display: 1\ntracker: {type: dtrack, tracker_to_display: {rotation: [[2, 0, 0], [0, 1, 0], [0, 0, "
       "1]]}}\n" +
           screen,
       "tracker.tracker_to_display.rotation: not a proper rotation matrix"},
      {"osteon_display: 1\ntracker: {type: dtrack, tracker_to_display: {shift: [0, 0, 0]}}\n" + screen,
       "tracker.tracker_to_display.shift: unknown key"},
      {"osteon_display: 1\ntracker: {type: simulated}\n" + screen, "a simulated tracker needs its timeline"},
  };
  for (const auto& [text, why] : cases) {
    auto c = parseDisplayConfig(text, "bad.yaml", "/tmp");
    ASSERT_FALSE(c) << text;
    const std::string& message = c.error().message;
    EXPECT_EQ(message.rfind("bad.yaml", 0), 0u) << message;
    EXPECT_NE(message.find(why), std::string::npos) << "expected '" << why << "' in: " << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
}

TEST(DisplayConfigFile, AMissingFileIsNamed) {
  auto c = readDisplayConfig("/no/such/display.yaml");
  ASSERT_FALSE(c);
  EXPECT_NE(c.error().message.find("/no/such/display.yaml"), std::string::npos) << c.error().message;
}

}  // namespace
}  // namespace osteon::formats
