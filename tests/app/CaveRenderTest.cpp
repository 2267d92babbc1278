// The shipped four-wall CAVE config, headless (Xvfb + Mesa): each wall's image
// shows what lies behind it from the head, as the wall's off-axis frustum
// predicts, whether the walls share one window or have one each, and follows a
// tracked head.

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>

#include <osgDB/ReadFile>

#include "CliRunner.h"
#include "RenderTestSupport.h"
#include "formats/DisplayConfigFile.h"
#include "mesh/MeshExport.h"
#include "support/AnalyticMeshes.h"
#include "support/TempDir.h"

namespace osteon {
namespace {

using test::CommandResult;
using test::osteon;

// Each wall's viewport: 400 × 300 px. The front wall and the floor (3000 × 2250 mm)
// fill theirs; the side walls (2250 × 2250 mm) are letterboxed to 300 × 300 in it.
constexpr int kWallPx = 400, kHeightPx = 300;
constexpr float kHalfMm = 100;  // 200 mm cubes
// The first screen carries the text overlay: its status line ends below this row,
// and the distance table begins above this one.
constexpr int kTextBelowPx = 30, kTextAbovePx = 252;
// Each wall's name (a desktop preview's label) lies above this row.
constexpr int kLabelBelowPx = kHeightPx - 24;

struct PixelBox {
  int count = 0;
  double x0 = 1e9, y0 = 1e9, x1 = -1e9, y1 = -1e9;  // pixel edges, from the image's lower left
};

const std::filesystem::path kCave = std::filesystem::path(OSTEON_CONFIG_DIR) / "displays" / "cave.yaml";

// Pixels that differ from the background, within columns [x0, x1) and rows [y0, y1) counted from the bottom.
PixelBox drawnPixels(const osg::Image& image, int x0, int x1, int y0 = 0, int y1 = kHeightPx) {
  PixelBox box;
  const unsigned char background[3] = {31, 33, 41};  // the clear colour 0.12, 0.13, 0.16
  for (int y = std::max(y0, 0); y < std::min(y1, image.t()); ++y)
    for (int x = std::max(x0, 0); x < std::min(x1, image.s()); ++x) {
      const unsigned char* p = image.data(x, y);
      if (std::abs(p[0] - background[0]) + std::abs(p[1] - background[1]) + std::abs(p[2] - background[2]) < 24)
        continue;
      if (p[0] + p[1] + p[2] == 0) continue;  // a letterbox bar beside a side wall
      ++box.count;
      box.x0 = std::min<double>(box.x0, x - x0);
      box.x1 = std::max<double>(box.x1, x + 1 - x0);
      box.y0 = std::min<double>(box.y0, y);
      box.y1 = std::max<double>(box.y1, y + 1);
    }
  return box;
}

// Where the cube's image lies on `wall`, from `head`: the bounding box of its eight
// corners carried along their rays onto the wall's plane, in the wall's pixels.
PixelBox predictedBox(const device::ScreenRect& wall, const Vec3& head, const Vec3& centre) {
  const Vec3 right = wall.lower_right - wall.lower_left, up = wall.upper_left - wall.lower_left;
  const Vec3 normal = normalized(cross(right, up));
  PixelBox box;
  for (int c = 0; c < 8; ++c) {
    const Vec3 corner =
        centre + Vec3{c & 1 ? kHalfMm : -kHalfMm, c & 2 ? kHalfMm : -kHalfMm, c & 4 ? kHalfMm : -kHalfMm};
    const double t = dot(wall.lower_left - head, normal) / dot(corner - head, normal);
    const Vec3 on_wall = head + t * (corner - head) - wall.lower_left;
    // The wall's pixels keep its aspect: as wide as its height allows, centred.
    const double width_px = std::min<double>(kWallPx, kHeightPx * norm(right) / norm(up));
    const double x = (kWallPx - width_px) / 2 + dot(on_wall, right) / dot(right, right) * width_px,
                 y = dot(on_wall, up) / dot(up, up) * kHeightPx;
    box.x0 = std::min(box.x0, x);
    box.x1 = std::max(box.x1, x);
    box.y0 = std::min(box.y0, y);
    box.y1 = std::max(box.y1, y);
  }
  return box;
}

void expectSameBox(const PixelBox& got, const PixelBox& want, const std::string& what) {
  EXPECT_GT(got.count, 100) << what;
  EXPECT_NEAR(got.x0, want.x0, 1.5) << what;
  EXPECT_NEAR(got.x1, want.x1, 1.5) << what;
  EXPECT_NEAR(got.y0, want.y0, 1.5) << what;
  EXPECT_NEAR(got.y1, want.y1, 1.5) << what;
  // The largest edge error, for the record (--gtest_output=json).
  const double error = std::max(
      {std::abs(got.x0 - want.x0), std::abs(got.x1 - want.x1), std::abs(got.y0 - want.y0), std::abs(got.y1 - want.y1)});
  std::string key = what;
  std::replace_if(
      key.begin(), key.end(), [](char c) { return !std::isalnum(static_cast<unsigned char>(c)); }, '_');
  ::testing::Test::RecordProperty(key + "_edge_error_px", std::to_string(error));
}

osg::ref_ptr<osg::Image> readImage(const std::filesystem::path& png) {
  osg::ref_ptr<osg::Image> image = osgDB::readRefImageFile(png.string());
  EXPECT_TRUE(image) << png;
  return image;
}

class CaveRender : public ::testing::Test {
 protected:
  void SetUp() override {
    auto config = formats::readDisplayConfig(kCave);
    ASSERT_TRUE(config) << config.error().message;
    cave = *config;
    // LPS, seen from the front (anterior): display x = LPS x, y = LPS z, z = −LPS y.
    // The cubes' common centre is the origin, which the viewer puts 700 mm in front
    // of the head (the config's scene_distance_mm: 500): "front" lies right and beyond
    // the front wall, "side" to the left, nearer, so the left wall shows it.
    std::filesystem::create_directories(dir / "bones");
    ASSERT_TRUE(mesh::writeMeshes({test::cubeMesh("front", kHalfMm, {800, 400, 0})}, dir / "bones" / "front.stl"));
    ASSERT_TRUE(mesh::writeMeshes({test::cubeMesh("side", kHalfMm, {-800, -400, 0})}, dir / "bones" / "side.stl"));
  }
  Vec3 displayOf(const Vec3& lps) const {
    const Vec3 centre = cave.head_mm - Vec3{0, 0, cave.sceneDistance()};
    return centre + Vec3{lps[0], lps[2], -lps[1]};
  }
  CommandResult view(const std::string& display, const std::string& shot, const std::string& extra) {
    return osteon("-q view " + (dir / "bones").string() + " --display " + display +
                  " --stereo mono --no-help --screenshot " + (dir / shot).string() + " " + extra);
  }
  // The front and left walls' images against the prediction from `head`; the right
  // wall and the floor show nothing.
  void expectWalls(const osg::Image& image, const Vec3& head, const std::string& what) {
    expectSameBox(drawnPixels(image, 0, kWallPx, kTextBelowPx, kTextAbovePx),
                  predictedBox(cave.screens[0].corners, head, displayOf({800, 400, 0})), what + ": front wall");
    expectSameBox(drawnPixels(image, kWallPx, 2 * kWallPx, 0, kLabelBelowPx),
                  predictedBox(cave.screens[1].corners, head, displayOf({-800, -400, 0})), what + ": left wall");
    EXPECT_EQ(drawnPixels(image, 2 * kWallPx, 3 * kWallPx, 0, kLabelBelowPx).count, 0) << what << ": right wall";
    EXPECT_EQ(drawnPixels(image, 3 * kWallPx, 4 * kWallPx, 0, kLabelBelowPx).count, 0) << what << ": floor";
    // Each wall is named at its top.
    for (int w = 0; w < 4; ++w)
      EXPECT_GT(drawnPixels(image, w * kWallPx, (w + 1) * kWallPx, kLabelBelowPx, kHeightPx).count, 20)
          << what << ": the label of wall " << w;
  }

  test::TempDir dir;
  device::DisplayConfig cave;
};

TEST_F(CaveRender, EachWallShowsWhatLiesBehindItFromTheHead) {
  OSTEON_REQUIRE_DISPLAY();
  CommandResult r = view(kCave.string(), "cave.png", "--tracker none --size 1600x300");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  auto image = readImage(dir / "cave.png");
  ASSERT_TRUE(image);
  ASSERT_EQ(image->s(), 4 * kWallPx);
  expectWalls(*image, cave.head_mm, "head at rest");
}

TEST_F(CaveRender, EveryWallFollowsTheTrackedHead) {
  OSTEON_REQUIRE_DISPLAY();
  const Vec3 head{-300, 1650, 100};
  test::writeBytes(dir / "head.timeline.json",
                   R"({"osteon_timeline": 1, "keys": [{"t": 0, "head": {"position_mm": [-300, 1650, 100]}}]})");
  CommandResult r = view(kCave.string(), "tracked.png",
                         "--tracker simulated:" + (dir / "head.timeline.json").string() + " --size 1600x300");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  auto image = readImage(dir / "tracked.png");
  ASSERT_TRUE(image);
  expectWalls(*image, head, "head moved");
  // The move is large on the wall the head came close to: the left wall's cube grows.
  const PixelBox at_rest = predictedBox(cave.screens[1].corners, cave.head_mm, displayOf({-800, -400, 0}));
  const PixelBox moved = predictedBox(cave.screens[1].corners, head, displayOf({-800, -400, 0}));
  EXPECT_GT(std::abs(moved.x0 - at_rest.x0), 10);
}

TEST_F(CaveRender, WallsInWindowsOfTheirOwnShowTheSameAsInViewports) {
  OSTEON_REQUIRE_DISPLAY();
  // The front and left walls of the shipped CAVE, each in a window of its own.
  auto wall = [&](size_t s) {
    const device::ScreenRect& r = cave.screens[s].corners;
    auto list = [](const Vec3& v) {
      return "[" + std::to_string(v[0]) + ", " + std::to_string(v[1]) + ", " + std::to_string(v[2]) + "]";
    };
    return "  - {name: " + cave.screens[s].name + ", window: " + cave.screens[s].name +
           ", lower_left_mm: " + list(r.lower_left) + ", lower_right_mm: " + list(r.lower_right) +
           ", upper_left_mm: " + list(r.upper_left) + "}\n";
  };
  test::writeBytes(dir / "two.yaml",
                   "osteon_display: 1\nhead_mm: [0, 1650, 0]\nscene_distance_mm: 500\n"
                   "windows:\n  - {name: front, width: 400, height: 300}\n"
                   "  - {name: left, x: 460, width: 400, height: 300}\nscreens:\n" +
                       wall(0) + wall(1));
  CommandResult r = view((dir / "two.yaml").string(), "two.png", "");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  auto front = readImage(dir / "two-front.png");
  auto left = readImage(dir / "two-left.png");
  ASSERT_TRUE(front && left) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "two.png"));
  expectSameBox(drawnPixels(*front, 0, kWallPx, kTextBelowPx, kTextAbovePx),
                predictedBox(cave.screens[0].corners, cave.head_mm, displayOf({800, 400, 0})), "front window");
  expectSameBox(drawnPixels(*left, 0, kWallPx, 0, kLabelBelowPx),
                predictedBox(cave.screens[1].corners, cave.head_mm, displayOf({-800, -400, 0})), "left window");
}

TEST_F(CaveRender, AWindowOfAnotherShapeIsLetterboxedAndSaysWhichSizeFits) {
  OSTEON_REQUIRE_DISPLAY();
  // The README's first try of old: 1600 × 1000, each wall a 400 × 1000 column.
  const CommandResult r =
      osteon("view " + (dir / "bones").string() + " --display " + kCave.string() +
             " --stereo mono --no-help --tracker none --size 1600x1000 --screenshot " + (dir / "tall.png").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("screen 'front': 400×1000 px for 3000×2250 mm, drawn 400×300 (letterboxed; window 'cave' at "
                          "1600×300 shows it whole)"),
            std::string::npos)
      << r.output;
  auto image = readImage(dir / "tall.png");
  ASSERT_TRUE(image);
  // Black above and below the front wall's 400 × 300, its background inside.
  const unsigned char* bar = image->data(200, 20);
  const unsigned char* inside = image->data(200, 500);
  EXPECT_EQ(bar[0] + bar[1] + bar[2], 0);
  EXPECT_EQ(inside[0], 31);
  EXPECT_EQ(inside[2], 41);
}

TEST_F(CaveRender, TheOverlayGoesOnTheChosenWallOnly) {
  OSTEON_REQUIRE_DISPLAY();
  CommandResult r = osteon("view " + (dir / "bones").string() + " --display " + kCave.string() +
                           " --stereo mono --tracker none --size 1600x300 --overlay-screen floor --screenshot " +
                           (dir / "floor.png").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  auto image = readImage(dir / "floor.png");
  ASSERT_TRUE(image);
  // The status line (bottom left) and the distance table (top right) on the floor, none on the front wall.
  EXPECT_GT(drawnPixels(*image, 3 * kWallPx, 4 * kWallPx, 0, kTextBelowPx).count, 50);
  EXPECT_EQ(drawnPixels(*image, 0, kWallPx, 0, kTextBelowPx).count, 0);
  const CommandResult bad = osteon("view " + (dir / "bones").string() + " --display " + kCave.string() +
                                   " --stereo mono --overlay-screen ceiling --screenshot " + (dir / "x.png").string());
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.output.find("--overlay-screen: overlay_screen: no screen named 'ceiling'"), std::string::npos)
      << bad.output;
}

}  // namespace
}  // namespace osteon
