// osteon view rendering headless (Xvfb + Mesa): screenshots of two boxes moved
// into and out of contact, checked pixel by pixel.

#include <gtest/gtest.h>

#include <algorithm>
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

// In a test body: render tests need an X display (test.sh runs ctest under
// xvfb-run); without one they skip, but fail when CI is set.
struct PixelCensus {
  int red = 0;                                // the overlap highlight: pure red
  int yellow = 0;                             // the nearest-points line and its label
  int left = 0, right = 0;                    // lit bone surfaces: ivory (R > B) and blue (B > R)
  double red_x = 0, left_x = 0, right_x = 0;  // mean column of each
};

PixelCensus census(const std::filesystem::path& png) {
  PixelCensus c;
  osg::ref_ptr<osg::Image> image = osgDB::readRefImageFile(png.string());
  EXPECT_TRUE(image) << png;
  if (!image) return c;
  EXPECT_EQ(image->getPixelFormat(), static_cast<GLenum>(GL_RGB));
  for (int y = 0; y < image->t(); ++y)
    for (int x = 0; x < image->s(); ++x) {
      const unsigned char* p = image->data(x, y);
      const int r = p[0], g = p[1], b = p[2];
      if (r >= 250 && g <= 5 && b <= 5) {
        ++c.red;
        c.red_x += x;
      } else if (r >= 250 && g >= 250 && b <= 5) {
        ++c.yellow;
      } else if (std::max({r, g, b}) > 60 && r - b > 40) {
        ++c.left;
        c.left_x += x;
      } else if (std::max({r, g, b}) > 60 && b - r > 40) {
        ++c.right;
        c.right_x += x;
      }
    }
  if (c.red) c.red_x /= c.red;
  if (c.left) c.left_x /= c.left;
  if (c.right) c.right_x /= c.right;
  return c;
}

class ViewRender : public ::testing::Test {
 protected:
  void SetUp() override { ASSERT_TRUE(io::writeLabelVolume(test::twoLabelBlocks(), dir / "blocks.seg.nrrd")); }

  // Moves the right box by dx mm along x and takes a screenshot.
  CommandResult shoot(double dx, const std::string& name) {
    const auto scene = dir / (name + ".scene.json");
    EXPECT_TRUE(formats::writePlacements({{"right", {kIdentity3, {dx, 0, 0}}}}, scene));
    return osteon("view " + (dir / "blocks.seg.nrrd").string() + " --scene " + scene.string() + " --screenshot " +
                  (dir / (name + ".png")).string() + " --size 480x360 --no-help --select right");
  }
  // The distance the table printed for the pair, or -1 for an overlap.
  static double printedDistance(const std::string& output) {
    std::smatch m;
    if (std::regex_search(output, m, std::regex(R"(left - right\s+overlap)"))) return -1;
    if (std::regex_search(output, m, std::regex(R"(left - right\s+([0-9.]+) mm)"))) return std::stod(m[1]);
    ADD_FAILURE() << "no distance for left - right in:\n" << output;
    return -2;
  }
  test::TempDir dir;
};

TEST_F(ViewRender, OverlapTurnsRedExactlyWhileTheBoxesOverlap) {
  OSTEON_REQUIRE_DISPLAY();
  // The boxes' faces are 6 mm apart: 4.5 mm leaves 1.5 mm, 7.5 mm overlaps by 1.5 mm.
  const std::pair<double, bool> steps[] = {{0, false}, {-4.5, false}, {-7.5, true}, {-4.5, false}};
  int n = 0;
  double apart_mm = 0;  // the distance as meshed, unmoved: near 6 mm
  for (const auto& [dx, overlapping] : steps) {
    const std::string name = "step" + std::to_string(n++);
    CommandResult r = shoot(dx, name);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const PixelCensus c = census(dir / (name + ".png"));
    ASSERT_GT(c.left, 1000) << name;  // both boxes are in the picture
    ASSERT_GT(c.right, 1000) << name;
    EXPECT_LT(c.left_x, c.right_x) << name;  // from the front, +x (where "right" lies) is on screen right
    const double distance = printedDistance(r.output);
    if (overlapping) {
      EXPECT_EQ(distance, -1) << r.output;
      // Flat faces pushed past each other: the deepest point of one inside the
      // other lies as deep as the move beyond the gap as meshed.
      std::smatch m;
      ASSERT_TRUE(
          std::regex_search(r.output, m, std::regex(R"(left - right\s+overlap ([0-9.]+) mm deep, ([0-9.]+) mL)")))
          << r.output;
      EXPECT_NEAR(std::stod(m[1]), -dx - apart_mm, 0.05) << r.output;
      EXPECT_GT(std::stod(m[2]), 0) << r.output;
      EXPECT_GT(c.red, 50) << name;
      // The highlight sits where the boxes meet, between their two centres on screen.
      EXPECT_GT(c.red_x, c.left_x) << name;
      EXPECT_LT(c.red_x, c.right_x) << name;
    } else {
      EXPECT_EQ(c.red, 0) << name << " at " << dx << " mm";
      if (dx == 0) apart_mm = distance;
      EXPECT_NEAR(apart_mm, 6, 0.5) << r.output;
      EXPECT_NEAR(distance, apart_mm + dx, 0.01) << r.output;  // flat faces: the gap shrinks by the move
      EXPECT_GT(c.yellow, 20) << name;                         // the nearest-points line and its label
    }
  }
}

// The shares of pixels in the help's area (top left) darker than the background
// (the help's backdrop panel) and as bright as its text.
struct HelpArea {
  double dark = -1, bright = -1;
};
HelpArea helpArea(const std::filesystem::path& png) {
  osg::ref_ptr<osg::Image> image = osgDB::readRefImageFile(png.string());
  EXPECT_TRUE(image) << png;
  if (!image) return {};
  int dark = 0, bright = 0, all = 0;
  for (int row = 40; row < 180; ++row)  // from the top; OSG images start at the bottom
    for (int x = 20; x < 300; ++x, ++all) {
      const unsigned char* p = image->data(x, image->t() - 1 - row);
      dark += std::max({p[0], p[1], p[2]}) < 27;  // the background is (31, 33, 41)
      bright += std::min({p[0], p[1], p[2]}) > 180;
    }
  return {static_cast<double>(dark) / all, static_cast<double>(bright) / all};
}

TEST_F(ViewRender, TheHelpHasADarkBackdropAndHidingItHidesTheBackdropToo) {
  OSTEON_REQUIRE_DISPLAY();
  const std::string view = "view " + (dir / "blocks.seg.nrrd").string() + " --size 800x600 --screenshot ";
  CommandResult with = osteon(view + (dir / "help.png").string());
  ASSERT_EQ(with.exit_code, 0) << with.output;
  CommandResult without = osteon(view + (dir / "no-help.png").string() + " --no-help");
  ASSERT_EQ(without.exit_code, 0) << without.output;
  // The help is drawn once into a texture and shown from it: the text must be there.
  EXPECT_GT(helpArea(dir / "help.png").dark, 0.6);
  EXPECT_GT(helpArea(dir / "help.png").bright, 0.004);
  EXPECT_LT(helpArea(dir / "no-help.png").dark, 0.05);
  EXPECT_LT(helpArea(dir / "no-help.png").bright, 0.001);
}

// Eight boxes of 8 mm, 4 mm apart in a row of four over a row of four: 28 pairs,
// so a full table runs down a short window to its status line.
LabelledVolume eightBlocks() {
  VolumeGeometry g;
  g.size = {52, 28, 12};
  LabelledVolume l;
  l.image = LabelImage(g, 0);
  for (uint8_t b = 0; b < 8; ++b) {
    const int64_t i0 = 4 + 12 * (b % 4), j0 = 4 + 12 * (b / 4);
    for (int64_t k = 2; k < 10; ++k)
      for (int64_t j = j0; j < j0 + 8; ++j)
        for (int64_t i = i0; i < i0 + 8; ++i) l.image.at(i, j, k) = b + 1;
    l.table.labels.push_back({static_cast<uint8_t>(b + 1), "box" + std::to_string(b + 1), defaultLabelColor(b)});
  }
  return l;
}

// Pixels as bright as text (every channel above 100) in the bottom rows of the
// picture, where the status line is, left of column `columns`; and the column
// right of the rightmost.
struct BrightPixels {
  int count = -1, right_of = 0;
};
BrightPixels brightPixelsInTheStatusLine(const std::filesystem::path& png, int rows, int columns = 1 << 30) {
  osg::ref_ptr<osg::Image> image = osgDB::readRefImageFile(png.string());
  EXPECT_TRUE(image) << png;
  if (!image) return {};
  BrightPixels bright{0, 0};
  for (int y = 0; y < rows; ++y)  // OSG images start at the bottom
    for (int x = 0; x < std::min(columns, image->s()); ++x) {
      const unsigned char* p = image->data(x, y);
      if (std::min({p[0], p[1], p[2]}) <= 100) continue;
      ++bright.count;
      bright.right_of = std::max(bright.right_of, x + 1);
    }
  return bright;
}

// The status line (which carries the prompts: "unsaved moves: …") is drawn over the
// table: where a long table reaches down to it, the status's panel dims the
// table's text under it, so its bright pixels are the status text's alone — as
// many as with a table of one row that stays far above it.
TEST_F(ViewRender, TheStatusLineIsDrawnOverATableThatReachesDownToIt) {
  OSTEON_REQUIRE_DISPLAY();
  ASSERT_TRUE(io::writeLabelVolume(eightBlocks(), dir / "eight.seg.nrrd"));
  const std::string view = "view " + (dir / "eight.seg.nrrd").string() + " --no-help --size 520x150 --select box1";
  CommandResult full = osteon(view + " --screenshot " + (dir / "full.png").string());
  ASSERT_EQ(full.exit_code, 0) << full.output;
  CommandResult short_table = osteon(view + " --table-rows 1 --screenshot " + (dir / "short.png").string());
  ASSERT_EQ(short_table.exit_code, 0) << short_table.output;
  constexpr int kStatusRows = 26;  // the status line's text and panel, from the bottom
  const BrightPixels status = brightPixelsInTheStatusLine(dir / "short.png", kStatusRows);
  ASSERT_GT(status.count, 100) << "no status text in the picture";
  const int status_columns = status.right_of;  // the status text's extent; its panel reaches a little beyond
  const int with_full_table = brightPixelsInTheStatusLine(dir / "full.png", kStatusRows, status_columns).count;
  // The full table does reach down into the status line, right of its text.
  EXPECT_GT(brightPixelsInTheStatusLine(dir / "full.png", kStatusRows).count - with_full_table, 200);
  EXPECT_NEAR(with_full_table, status.count, 0.02 * status.count);
}

TEST_F(ViewRender, BadRequestsExitWithOneLineAndWriteNothing) {
  const std::string labels = (dir / "blocks.seg.nrrd").string();
  const std::string shot = " --screenshot " + (dir / "x.png").string();
  ASSERT_TRUE(formats::writePlacements({{"femur", {}}}, dir / "wrong.scene.json"));
  test::writeBytes(dir / "broken.scene.json", "{\"osteon_scene\": 1, \"bones\": [");
  test::writeBytes(dir / "typo.display.yaml",
                   "osteon_display: 1\nstreo: anaglyph\nscreens: [{lower_left_mm: [-1, -1, 0], "
                   "lower_right_mm: [1, -1, 0], upper_left_mm: [-1, 1, 0]}]\n");
  const std::string cave = " --display " + std::string(OSTEON_CONFIG_DIR) + "/displays/cave.yaml";
  const std::pair<std::string, std::string> cases[] = {
      {"view " + (dir / "missing.seg.nrrd").string() + shot, "no such file or folder"},
      {"view " + labels + " --scene " + (dir / "wrong.scene.json").string() + shot, "'femur' is not in this scene"},
      {"view " + labels + " --scene " + (dir / "broken.scene.json").string() + shot, "not valid JSON"},
      {"view " + labels + " --scene " + (dir / "none.scene.json").string() + shot, "none.scene.json"},
      {"view " + labels + " --select femur" + shot, "no bone named 'femur'"},
      {"view " + labels + " --size 12x5000" + shot, "--size"},
      {"view " + labels + " --view sideways" + shot, "unknown direction 'sideways'"},
      {"view " + labels + " --stereo wobble" + shot, "--stereo: unknown mode 'wobble'"},
      {"view " + labels + " --tracker dtrack:abc" + shot, "the port must be a number"},
      {"view " + labels + " --tracker simulated:" + (dir / "none.timeline.json").string() + shot, "none.timeline.json"},
      {"view " + labels + " --tracker carrier:1" + shot, "unknown tracker 'carrier:1'"},
      {"view " + labels + " --ipd 10" + shot, "--ipd"},
      {"view " + labels + " --screen 5x5" + shot, "--screen"},
      {"view " + labels + " --replay 2", "go with --screenshot"},
      {"view " + labels + " --display " + (dir / "none.display.yaml").string() + shot,
       "none.display.yaml: no such file"},
      {"view " + labels + " --display " + (dir / "typo.display.yaml").string() + shot,
       "typo.display.yaml:2: streo: unknown key"},
      {"view " + labels + cave + " --screen 500x300" + shot, "--screen and --distance describe one monitor"},
      {"view " + labels + cave + " --tracker none" + shot, "quad-buffer"},  // Xvfb offers no quad-buffer visual
  };
  for (const auto& [arguments, why] : cases) {
    CommandResult r = osteon("-q " + arguments);
    EXPECT_EQ(r.exit_code, 2) << arguments << "\n" << r.output;
    EXPECT_NE(r.output.find(why), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("error"), std::string::npos) << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
    EXPECT_FALSE(std::filesystem::exists(dir / "x.png")) << arguments;
  }
}

}  // namespace
}  // namespace osteon
