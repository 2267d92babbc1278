// Every screen's camera, from the matrices the viewer hands OSG: a screen's corners
// must land on the corners of its image, for each eye, wherever the head is.

#include <gtest/gtest.h>

#include "device/SimulatedTracker.h"
#include "formats/DisplayConfigFile.h"
#include "osgkit/HeadTrackedDisplay.h"

namespace osteon::osgkit {
namespace {

const std::filesystem::path kDisplays = std::filesystem::path(OSTEON_CONFIG_DIR) / "displays";

// Display space → normalised device coordinates through eye `eye` of `screen`;
// the trackball view is the identity, so world = display − head_mm.
osg::Vec3d toNdc(const osgkit::HeadTrackedDisplay& display, size_t screen, int eye, const Vec3& p) {
  const Vec3& h = display.config().head_mm;
  const osg::Vec4d clip = osg::Vec4d(p[0] - h[0], p[1] - h[1], p[2] - h[2], 1) * display.eyeView(screen, eye) *
                          display.eyeProjection(screen, eye);
  return {clip.x() / clip.w(), clip.y() / clip.w(), clip.z() / clip.w()};
}

osg::ref_ptr<osgkit::HeadTrackedDisplay> caveWithHeadAt(const Vec3& head_mm, const Mat3& head_rotation = kIdentity3) {
  auto config = formats::readDisplayConfig(kDisplays / "cave.yaml");
  EXPECT_TRUE(config) << config.error().message;
  device::TimelineKey key;
  key.head = Pose{head_rotation, head_mm};
  osg::ref_ptr<osgkit::HeadTrackedDisplay> display = new osgkit::HeadTrackedDisplay(
      *config, std::make_unique<device::SimulatedTracker>(std::vector<device::TimelineKey>{key}));
  display->poll(0);
  display->place(osg::Matrixd::identity());
  return display;
}

void expectCornersOnTheImageCorners(const osgkit::HeadTrackedDisplay& display, const std::string& where) {
  for (size_t s = 0; s < display.screenCount(); ++s)
    for (int eye = -1; eye <= 1; ++eye) {
      const device::ScreenRect& r = display.config().screens[s].corners;
      const Vec3 upper_right = r.lower_right + (r.upper_left - r.lower_left);
      const std::pair<Vec3, osg::Vec2d> corners[] = {
          {r.lower_left, {-1, -1}}, {r.lower_right, {1, -1}}, {r.upper_left, {-1, 1}}, {upper_right, {1, 1}}};
      for (const auto& [corner, ndc] : corners) {
        const osg::Vec3d got = toNdc(display, s, eye, corner);
        const std::string what = where + ", " + display.config().screens[s].name + ", eye " + std::to_string(eye);
        EXPECT_NEAR(got.x(), ndc.x(), 1e-9) << what;
        EXPECT_NEAR(got.y(), ndc.y(), 1e-9) << what;
        EXPECT_GT(got.z(), -1) << what;  // between the near and far planes
        EXPECT_LT(got.z(), 1) << what;
      }
    }
}

TEST(HeadTrackedDisplay, EachCaveWallsCornersLandOnItsImageCornersForEveryEye) {
  expectCornersOnTheImageCorners(*caveWithHeadAt({0, 1650, 0}), "centred");
  expectCornersOnTheImageCorners(*caveWithHeadAt({-700, 1200, 600}), "off-centre");
  // Head turned 40° to the left: the eyes lie on a turned line; the walls stay put.
  expectCornersOnTheImageCorners(*caveWithHeadAt({300, 1700, -200}, axisAngleRotation({0, 1, 0}, 0.7)), "turned");
}

TEST(HeadTrackedDisplay, APointBetweenHeadAndWallIsSeenWhereTheRayMeetsTheWall) {
  const Vec3 head{-400, 1500, 300};
  auto display = caveWithHeadAt(head);
  // Towards the left wall (x = −1500): from the head through p, the ray meets it at
  // t = 1100 / 500, i.e. y = 1500 + 100 · 2.2 = 1720, z = 300 − 400 · 2.2 = −580.
  const Vec3 p{-900, 1600, -100};
  const osg::Vec3d ndc = toNdc(*display, 1, 0, p);
  // The left wall runs from z = 1125 (its left edge) to −1125, and 2250 mm high.
  EXPECT_NEAR(ndc.x(), 2 * (1125 + 580) / 2250.0 - 1, 1e-9);
  EXPECT_NEAR(ndc.y(), 2 * 1720 / 2250.0 - 1, 1e-9);
  // Straight ahead, the front wall (3000 mm wide, from x = −1500) shows a point
  // where the wall is right in front of the eye, whatever its depth.
  for (double z : {0.0, -800.0, -3000.0}) {
    const osg::Vec3d ahead = toNdc(*display, 0, 0, {-400, 1500, z});
    EXPECT_NEAR(ahead.x(), 2 * 1100 / 3000.0 - 1, 1e-9);
    EXPECT_NEAR(ahead.y(), 2 * 1500 / 2250.0 - 1, 1e-9);
  }
}

TEST(HeadTrackedDisplay, AHeadBehindAWallIsRefusedSaidAndTheHeadEasesBackToRest) {
  auto config = formats::readDisplayConfig(kDisplays / "cave.yaml");
  ASSERT_TRUE(config);
  device::TimelineKey good, behind;
  good.head = Pose{kIdentity3, {100, 1600, 200}};
  behind.t_s = 1;
  behind.head = Pose{kIdentity3, {0, 1600, -1300}};  // beyond the front wall (z = −1125)
  osg::ref_ptr<osgkit::HeadTrackedDisplay> display = new osgkit::HeadTrackedDisplay(
      *config, std::make_unique<device::SimulatedTracker>(std::vector<device::TimelineKey>{good, behind}));
  display->poll(0);
  EXPECT_EQ(display->headMm(), (Vec3{100, 1600, 200}));
  display->poll(1);
  EXPECT_EQ(display->headMm(), (Vec3{100, 1600, 200}));
  EXPECT_EQ(display->headSource(), device::HeadSource::Refused);
  EXPECT_NE(display->trackerStatus().find("head pose refused (175 mm behind screen 'front')"), std::string::npos)
      << display->trackerStatus();
  display->poll(5);  // still behind: after the hold, eased back to the rest head
  EXPECT_EQ(display->headMm(), config->head_mm);
}

}  // namespace
}  // namespace osteon::osgkit
