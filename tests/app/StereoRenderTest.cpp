// osteon view's stereo and head-tracked views, headless (Xvfb + Mesa): the
// parallax of a box in front of and behind the screen plane, and the shift a
// tracked head's move causes, against the off-axis geometry.

#include <gtest/gtest.h>

#include <cstdlib>
#include <regex>

#include <osgDB/ReadFile>

#include "CliRunner.h"
#include "RenderTestSupport.h"
#include "formats/PlacementsFile.h"
#include "io/LabelVolumeIO.h"
#include "support/LabelBlocks.h"
#include "support/TempDir.h"

namespace osteon {
namespace {

using test::CommandResult;
using test::osteon;

constexpr int kWidth = 480, kHeight = 300;
constexpr double kScreenWidthMm = 520, kDistanceMm = 600, kIpdMm = 64, kDepthMm = 150;

struct Centroids {
  double red_left = 0, green_left = 0, red_right = 0, green_right = 0;  // mean columns per image half
};

// Mean column of bright red and bright green pixels in each half of the image's
// middle rows (the overlay's text lies above and below), optionally within one
// horizontal viewport [x0, x1).
Centroids centroids(const std::filesystem::path& png, int x0 = 0, int x1 = kWidth) {
  Centroids c;
  osg::ref_ptr<osg::Image> image = osgDB::readRefImageFile(png.string());
  EXPECT_TRUE(image) << png;
  if (!image) return c;
  double sums[4] = {0, 0, 0, 0}, counts[4] = {0, 0, 0, 0};
  const int mid = (x0 + x1) / 2;
  for (int y = image->t() / 4; y < image->t() * 3 / 4; ++y)
    for (int x = x0; x < x1; ++x) {
      const unsigned char* p = image->data(x, y);
      const int half = x < mid ? 0 : 2;
      if (p[0] > 100) sums[half] += x - x0, ++counts[half];
      if (p[1] > 100) sums[half + 1] += x - x0, ++counts[half + 1];
    }
  for (int i = 0; i < 4; ++i) EXPECT_GT(counts[i], 30) << png << " channel/half " << i;
  c.red_left = sums[0] / counts[0];
  c.green_left = sums[1] / counts[1];
  c.red_right = sums[2] / counts[2];
  c.green_right = sums[3] / counts[3];
  return c;
}

class StereoRender : public ::testing::Test {
 protected:
  void SetUp() override {
    LabelledVolume blocks = test::twoLabelBlocks();
    for (LabelInfo& l : blocks.table.labels) l.color = {1, 1, 1};  // white: bright in every channel
    ASSERT_TRUE(io::writeLabelVolume(blocks, dir / "blocks.seg.nrrd"));
    // From the front (LPS −y is towards the viewer): "left" 150 mm behind the screen
    // plane and 40 mm to the left, "right" 150 mm in front and 40 mm to the right.
    ASSERT_TRUE(formats::writePlacements(
        {{"left", {kIdentity3, {-25, kDepthMm, 0}}}, {"right", {kIdentity3, {19, -kDepthMm, 0}}}},
        dir / "depth.scene.json"));
  }
  CommandResult view(const std::string& name, const std::string& extra) {
    return osteon("-q view " + (dir / "blocks.seg.nrrd").string() + " --scene " + (dir / "depth.scene.json").string() +
                  " --no-help --size " + std::to_string(kWidth) + "x" + std::to_string(kHeight) +
                  " --screen 520x325 --distance 600 --ipd 64 --screenshot " + (dir / (name + ".png")).string() + " " +
                  extra);
  }
  test::TempDir dir;
};

// Screen parallax of a point `depth` in front of the screen (negative: behind):
// the left eye's image lies this far right of the right eye's, in mm on the screen.
double crossedParallaxMm(double depth) { return kIpdMm * depth / (kDistanceMm - depth); }

TEST_F(StereoRender, AnaglyphParallaxIsCrossedInFrontAndUncrossedBehind) {
  OSTEON_REQUIRE_DISPLAY();
  CommandResult r = view("anaglyph", "--stereo anaglyph");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const Centroids c = centroids(dir / "anaglyph.png");
  const double px_per_mm = kWidth / kScreenWidthMm;
  // Red is the left eye, green the right eye.
  const double behind = c.red_left - c.green_left, in_front = c.red_right - c.green_right;
  RecordProperty("far_parallax_px", std::to_string(behind));
  RecordProperty("near_parallax_px", std::to_string(in_front));
  EXPECT_LT(behind, 0);
  EXPECT_GT(in_front, 0);
  EXPECT_NEAR(behind, crossedParallaxMm(-kDepthMm) * px_per_mm, 3);   // −12.8 mm ≈ −11.8 px
  EXPECT_NEAR(in_front, crossedParallaxMm(kDepthMm) * px_per_mm, 4);  // +21.3 mm ≈ +19.7 px
}

TEST_F(StereoRender, SideBySideGivesEachEyeItsHalfWithTheSameParallax) {
  OSTEON_REQUIRE_DISPLAY();
  CommandResult r = view("sbs", "--stereo side-by-side");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  // The left eye's view fills the left half, squeezed to half width.
  const Centroids left_eye = centroids(dir / "sbs.png", 0, kWidth / 2);
  const Centroids right_eye = centroids(dir / "sbs.png", kWidth / 2, kWidth);
  const double px_per_mm = kWidth / 2 / kScreenWidthMm;
  const double behind = left_eye.green_left - right_eye.green_left,
               in_front = left_eye.green_right - right_eye.green_right;
  RecordProperty("far_parallax_px", std::to_string(behind));
  RecordProperty("near_parallax_px", std::to_string(in_front));
  EXPECT_NEAR(behind, crossedParallaxMm(-kDepthMm) * px_per_mm, 2);
  EXPECT_NEAR(in_front, crossedParallaxMm(kDepthMm) * px_per_mm, 2.5);
}

TEST_F(StereoRender, MovingTheTrackedHeadShiftsNearAndFarAsTheOffAxisFrustumPredicts) {
  OSTEON_REQUIRE_DISPLAY();
  const auto timeline = dir / "head.timeline.json";
  test::writeBytes(timeline, R"({"osteon_timeline": 1, "keys": [
      {"t": 0, "head": {"position_mm": [0, 0, 600]}}, {"t": 1, "head": {"position_mm": [100, 0, 600]}}]})");
  CommandResult centred = view("centred", "--tracker simulated:" + timeline.string() + " --at 0");
  CommandResult moved = view("moved", "--tracker simulated:" + timeline.string() + " --at 1");
  ASSERT_EQ(centred.exit_code, 0) << centred.output;
  ASSERT_EQ(moved.exit_code, 0) << moved.output;
  const Centroids a = centroids(dir / "centred.png"), b = centroids(dir / "moved.png");
  const double px_per_mm = kWidth / kScreenWidthMm;
  // A point at depth d seen from (h, 0, D) meets the screen at h + (x − h)·D/(D − d):
  // moving the head by h shifts it by h·(1 − D/(D − d)).
  const double h = 100;
  const double far_shift = h * (1 - kDistanceMm / (kDistanceMm + kDepthMm));   // +20 mm: with the head
  const double near_shift = h * (1 - kDistanceMm / (kDistanceMm - kDepthMm));  // −33 mm: against it
  RecordProperty("far_shift_px", std::to_string(b.green_left - a.green_left));
  RecordProperty("near_shift_px", std::to_string(b.green_right - a.green_right));
  EXPECT_NEAR(b.green_left - a.green_left, far_shift * px_per_mm, 3);
  EXPECT_NEAR(b.green_right - a.green_right, near_shift * px_per_mm, 4);
}

}  // namespace
}  // namespace osteon

namespace osteon {
namespace {

TEST(StylusReplay, TheStylusGrabsABoneWithTheBigButtonAndCarriesIt) {
  OSTEON_REQUIRE_DISPLAY();
  test::TempDir dir;
  ASSERT_TRUE(io::writeLabelVolume(test::twoLabelBlocks(), dir / "blocks.seg.nrrd"));
  // Display space: the scene's centre (28, 15, 15) LPS on the screen, so "left" sits at
  // x = −13 mm. The stylus, 200 mm in front, points at it (−z), presses the big
  // button, rises 30 mm (display y = LPS +z) and lets go.
  const auto timeline = dir / "grab.timeline.json";
  test::writeBytes(timeline, R"({"osteon_timeline": 1, "keys": [
      {"t": 0.0, "stylus": {"position_mm": [-13, 0, 200]}, "big_button": 0},
      {"t": 0.5, "stylus": {"position_mm": [-13, 0, 200]}, "big_button": 1},
      {"t": 1.5, "stylus": {"position_mm": [-13, 30, 200]}, "big_button": 1},
      {"t": 2.0, "stylus": {"position_mm": [-13, 30, 200]}, "big_button": 0}]})");
  CommandResult r = osteon("view " + (dir / "blocks.seg.nrrd").string() + " --tracker simulated:" + timeline.string() +
                           " --replay 2.2 --no-help --size 480x300 --screenshot " + (dir / "grab.png").string() +
                           " --write-scene " + (dir / "after.scene.json").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  auto placed = formats::readPlacements(dir / "after.scene.json");
  ASSERT_TRUE(placed) << placed.error().message;
  ASSERT_EQ(placed->size(), 2u);
  const Vec3 moved = (*placed)[0].pose.translation_mm;
  EXPECT_NEAR(moved[0], 0, 1e-3);
  EXPECT_NEAR(moved[1], 0, 1e-3);
  EXPECT_NEAR(moved[2], 30, 1e-3);  // carried up with the stylus
  EXPECT_EQ((*placed)[0].pose.rotation, kIdentity3);
  EXPECT_EQ((*placed)[1].pose.translation_mm, (Vec3{0, 0, 0}));  // the other box stayed
  // The proximity report followed: 30 mm up, the 20 mm boxes no longer face each
  // other across the 5.6 mm gap; edge to edge sqrt(5.6² + 10²) ≈ 11.5 mm, a little
  // more where smoothing rounded the edges.
  std::smatch m;
  ASSERT_TRUE(std::regex_search(r.output, m, std::regex(R"(left - right\s+([0-9.]+) mm)"))) << r.output;
  EXPECT_GT(std::stod(m[1]), 11.4) << r.output;
  EXPECT_LT(std::stod(m[1]), 13.5) << r.output;
}

}  // namespace
}  // namespace osteon
