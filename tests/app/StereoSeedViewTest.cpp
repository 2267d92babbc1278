// The studio's stereo seed view as a user meets it, headless (Xvfb + Mesa): a
// simulated tracker's stylus places seeds on the slice planes standing in 3D and
// discards one; the session's log holds them where the planes are, and both eyes'
// images show the planes and the accepted seed.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include <osgDB/ReadFile>

#include "CliRunner.h"
#include "RenderTestSupport.h"
#include "common/LabelTable.h"
#include "formats/StudioScript.h"
#include "io/VolumeIO.h"
#include "support/TempDir.h"

namespace osteon::app {
namespace {

using test::CommandResult;
using test::osteon;
using Kind = formats::StudioActionKind;

constexpr int kShotWidth = 1200, kShotHeight = 750;  // on a 260 mm screen: 4.6 px a mm, halved across by side-by-side
constexpr int kOverlayRows = 40;                     // the status and tracker lines at the bottom

// Display space → world (LPS mm) as the view starts: the volume's centre on the
// screen (display origin), seen from the front, the patient's left and above
// along (0.55, −1, 0.45), head up: display z is that direction, x and y as
// gluLookAt makes them.
Vec3 displayToWorld(const Vec3& display, const Vec3& centre) {
  const Vec3 z = normalized(Vec3{0.55, -1, 0.45});
  const Vec3 x = normalized(cross(Vec3{0, 0, 1}, z));
  const Vec3 y = cross(z, x);
  return centre + display[0] * x + display[1] * y + display[2] * z;
}

struct Pixels {
  int64_t bone_coloured = 0, drawn = 0;  // accepted seeds' beige; anything but the background
};

// In columns [x0, x1) of the screenshot, above the overlay's lines.
Pixels countPixels(const osg::Image& image, int x0, int x1) {
  Pixels n;
  const Rgb beige = defaultLabelColor(0);  // the first bone's colour until it has labels
  for (int y = kOverlayRows; y < image.t(); ++y)
    for (int x = x0; x < x1; ++x) {
      const unsigned char* p = image.data(x, y);
      const int background[3] = {31, 33, 41};  // osgkit::DisplayOptions' (0.12, 0.13, 0.16)
      for (int c = 0; c < 3; ++c)
        if (std::abs(p[c] - background[c]) > 12) {
          ++n.drawn;
          break;
        }
      // Beige's hue, lit or not: red and green well above blue (CT grey has them equal).
      const double r = p[0], g = p[1], b = p[2];
      if (r > b + 40 && g > b + 25 && r > 0.8 * g * beige[0] / beige[1]) ++n.bone_coloured;
    }
  return n;
}

class StereoSeedView : public ::testing::Test {
 protected:
  void SetUp() override { ASSERT_EQ(osteon("phantom -q --size 120,120,70 -o " + dir.path().string()).exit_code, 0); }
  // The studio on the phantom, the stylus played from `keys` (timeline JSON keys).
  CommandResult replay(const std::string& name, const std::string& keys) {
    const auto timeline = dir / (name + ".timeline.json");
    test::writeBytes(timeline, R"({"osteon_timeline": 1, "keys": [)" + keys + "]}");
    return osteon("studio " + (dir / "knee.nrrd").string() + " --session " + (dir / (name + ".session.json")).string() +
                  " --tracker simulated:" + timeline.string() + " --stereo side-by-side --screen 260x162 --size " +
                  std::to_string(kShotWidth) + "x" + std::to_string(kShotHeight) + " --replay 2.2 --screenshot " +
                  (dir / (name + ".png")).string());
  }
  test::TempDir dir;
};

TEST_F(StereoSeedView, TheStylusPlacesSeedsOnThePlanesAndTheSmallButtonDiscardsOne) {
  OSTEON_REQUIRE_DISPLAY();
  // The phantom: 120 × 120 × 70 voxels; the planes go through the voxel nearest
  // its centre, (60, 60, 35).
  auto ct = io::readCtVolume(dir / "knee.nrrd");
  ASSERT_TRUE(ct) << ct.error().message;
  const VolumeGeometry& g = ct->volume.geometry;
  const Vec3 centre = g.indexToLps({59.5, 59.5, 34.5}), planes = g.indexToLps({60, 60, 35});
  // A at display (−5, 13, 21): 2 mm in front of the sagittal plane, on the side the
  // eyes see, further off the others. B at (−30, −5, 0): 5.4 mm above the axial
  // plane. The big button at both, then the small one at B.
  CommandResult r = replay("placed", R"(
      {"t": 0.0, "stylus": {"position_mm": [-5, 13, 21]}, "big_button": 0, "small_button": false},
      {"t": 0.3, "stylus": {"position_mm": [-5, 13, 21]}, "big_button": 1},
      {"t": 0.5, "stylus": {"position_mm": [-5, 13, 21]}, "big_button": 0},
      {"t": 0.8, "stylus": {"position_mm": [-30, -5, 0]}, "big_button": 0},
      {"t": 1.0, "stylus": {"position_mm": [-30, -5, 0]}, "big_button": 1},
      {"t": 1.2, "stylus": {"position_mm": [-30, -5, 0]}, "big_button": 0},
      {"t": 1.5, "stylus": {"position_mm": [-30, -5, 0]}, "small_button": true},
      {"t": 1.7, "stylus": {"position_mm": [-30, -5, 0]}, "small_button": false},
      {"t": 1.9, "stylus": {"position_mm": [60, 60, 150]}})");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  auto saved = formats::readStudioSession(dir / "placed.session.json");
  ASSERT_TRUE(saved) << saved.error().message;
  const auto& log = saved->log;
  ASSERT_EQ(log.size(), 3u) << r.output;
  const Vec3 a = displayToWorld({-5, 13, 21}, centre), b = displayToWorld({-30, -5, 0}, centre);
  EXPECT_EQ(log[0].kind, Kind::AddSeed);
  EXPECT_EQ(log[0].bone, "bone-1");
  EXPECT_NEAR(log[0].at_lps_mm[0], planes[0], 1e-6);  // on the sagittal plane …
  EXPECT_NEAR(log[0].at_lps_mm[1], a[1], 0.01);       // … where the tip was
  EXPECT_NEAR(log[0].at_lps_mm[2], a[2], 0.01);
  EXPECT_EQ(log[1].kind, Kind::AddSeed);
  EXPECT_NEAR(log[1].at_lps_mm[0], b[0], 0.01);
  EXPECT_NEAR(log[1].at_lps_mm[1], b[1], 0.01);
  EXPECT_NEAR(log[1].at_lps_mm[2], planes[2], 1e-6);  // on the axial plane
  EXPECT_EQ(log[2].kind, Kind::DiscardNear);
  EXPECT_EQ(norm(log[2].at_lps_mm - log[1].at_lps_mm), 0);

  // Each eye's half shows the planes and the accepted seed A (its sphere, its disc
  // on the sagittal slice); the same view with no press shows no such colour.
  CommandResult none = replay("none", R"({"t": 0.0, "stylus": {"position_mm": [60, 60, 150]}})");
  ASSERT_EQ(none.exit_code, 0) << none.output;
  osg::ref_ptr<osg::Image> placed = osgDB::readRefImageFile((dir / "placed.png").string());
  osg::ref_ptr<osg::Image> empty = osgDB::readRefImageFile((dir / "none.png").string());
  ASSERT_TRUE(placed && empty);
  ASSERT_EQ(placed->s(), kShotWidth);
  for (int eye = 0; eye < 2; ++eye) {
    const int x0 = eye * kShotWidth / 2, x1 = x0 + kShotWidth / 2;
    const Pixels with = countPixels(*placed, x0, x1), without = countPixels(*empty, x0, x1);
    RecordProperty(eye == 0 ? "left_eye_seed_px" : "right_eye_seed_px", std::to_string(with.bone_coloured));
    EXPECT_GT(with.drawn, 20000) << "eye " << eye;  // the planes
    EXPECT_GT(with.bone_coloured, 20) << "eye " << eye;
    EXPECT_LT(without.bone_coloured, 3) << "eye " << eye;
  }
  // The eyes see the planes from apart: their halves differ.
  int64_t differing = 0;
  for (int y = kOverlayRows; y < kShotHeight; ++y)
    for (int x = 0; x < kShotWidth / 2; ++x)
      if (std::abs(placed->data(x, y)[0] - placed->data(x + kShotWidth / 2, y)[0]) > 30) ++differing;
  EXPECT_GT(differing, 200);
}

TEST_F(StereoSeedView, ReplayGoesWithAScreenshotAndIsRefusedBeforeAnyWork) {
  CommandResult r = osteon("studio " + (dir / "knee.nrrd").string() + " --replay 1");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--replay goes with --screenshot"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace osteon::app
