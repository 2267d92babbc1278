// A lesson framed on one bone of a real CT: the 3 mm CT (../shared, TotalSegmentator's
// reference, CC BY 4.0: see its LICENSE.txt and CITATION.txt) segmented from its
// interior seeds and meshed; a scene with `view: {frame: [vertebrae_L1]}` makes L1
// fill the window, and `names: [vertebrae_L1]` draws that one name only.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>

#include <osgDB/ReadFile>

#include "CliRunner.h"
#include "RenderTestSupport.h"
#include "io/LabelVolumeIO.h"
#include "support/LabelBlocks.h"
#include "support/SharedData.h"
#include "support/TempDir.h"

namespace osteon {
namespace {

using test::osteon;

bool background(const unsigned char* p) { return std::abs(p[0] - 31) + std::abs(p[1] - 33) + std::abs(p[2] - 41) < 24; }

// The box around the pixels where two pictures of the same size differ (rows from the bottom).
struct Box {
  int pixels = 0, x0 = 1 << 30, x1 = -1, y0 = 1 << 30, y1 = -1;
  int width() const { return pixels ? x1 - x0 + 1 : 0; }
  int height() const { return pixels ? y1 - y0 + 1 : 0; }
};
Box differences(const osg::Image& a, const osg::Image& b) {
  Box box;
  for (int y = 0; y < a.t(); ++y)
    for (int x = 0; x < a.s(); ++x) {
      const unsigned char *p = a.data(x, y), *q = b.data(x, y);
      if (std::abs(p[0] - q[0]) + std::abs(p[1] - q[1]) + std::abs(p[2] - q[2]) < 30) continue;
      ++box.pixels;
      box.x0 = std::min(box.x0, x), box.x1 = std::max(box.x1, x);
      box.y0 = std::min(box.y0, y), box.y1 = std::max(box.y1, y);
    }
  return box;
}

TEST(LessonFraming, AViewFramingL1OfTheRealCtFillsTheWindowAndOneNameIsDrawn) {
  if (!std::getenv("DISPLAY")) {
    if (std::getenv("CI")) FAIL() << "no X display, and CI is set";
    GTEST_SKIP() << "no X display (run under xvfb-run)";
  }
  OSTEON_REQUIRE_REFERENCE_CT(reference);
  test::TempDir dir;
  const std::string d = dir.path().string();
  ASSERT_EQ(osteon("segment -q " + (reference / "ct.nii.gz").string() + " --seeds " +
                   (reference / "seeds-interior.mrk.json").string() + " -o " + d + "/labels.seg.nrrd")
                .exit_code,
            0);
  ASSERT_EQ(osteon("mesh -q " + d + "/labels.seg.nrrd -o " + d + "/meshes").exit_code, 0);
  std::ofstream(dir / "framing.scene.yaml") << R"(osteon_scene_script: 1
title: "L1, framed"
bones: {meshes: meshes}
display: {size: 1280x800}
step_list: false
steps:
  - view: {frame: [vertebrae_L1]}
  - names: [vertebrae_L1]
  - screenshot: one-name.png
  - names: off
  - screenshot: no-names.png
  - names: on
  - screenshot: every-name.png
  - names: off
  - hide: all
  - show: vertebrae_L1
  - screenshot: alone.png
)";
  const test::CommandResult run = osteon("run --headless " + d + "/framing.scene.yaml -o " + d + "/out");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  auto read = [&](const std::string& name) { return osgDB::readRefImageFile((dir / "out" / name).string()); };
  const auto one = read("one-name.png"), none = read("no-names.png"), every = read("every-name.png"),
             alone = read("alone.png");
  ASSERT_TRUE(one && none && every && alone);

  // L1 alone, framed: its pixels (all that is not background above the status line).
  int l1 = 0;
  const int status_rows = 30;
  for (int y = status_rows; y < alone->t(); ++y)
    for (int x = 0; x < alone->s(); ++x) l1 += !background(alone->data(x, y));
  const double share = static_cast<double>(l1) / (alone->s() * (alone->t() - status_rows));
  RecordProperty("l1_share_percent", std::to_string(100 * share));
  std::printf("L1 framed: %.1f %% of the window; ", 100 * share);
  EXPECT_GE(share, 0.30);

  // One name: the pixels the names change lie in one label's box; every name's spread wide.
  const Box named = differences(*one, *none), all_named = differences(*every, *none);
  std::printf("one name: %d pixels in %d x %d; every name: %d pixels in %d x %d\n", named.pixels, named.width(),
              named.height(), all_named.pixels, all_named.width(), all_named.height());
  EXPECT_GT(named.pixels, 100) << "no name drawn";
  EXPECT_LT(named.width(), 250);
  EXPECT_LT(named.height(), 40);
  EXPECT_GT(all_named.pixels, 4 * named.pixels)
      << "the other bones' names were not drawn either: the test proves little";
}

// `scale: {fill: F}` on a desktop window: the bones, framed from the front, span F of
// the window (two boxes side by side, wider than the window is: its width); `life`
// keeps the viewer's framing of their bounding sphere, which is smaller.
TEST(LessonFraming, ScaleFillOnADesktopMakesTheBonesSpanThatShareOfTheWindow) {
  if (!std::getenv("DISPLAY")) {
    if (std::getenv("CI")) FAIL() << "no X display, and CI is set";
    GTEST_SKIP() << "no X display (run under xvfb-run)";
  }
  test::TempDir dir;
  ASSERT_TRUE(io::writeLabelVolume(test::twoLabelBlocks(), dir / "blocks.seg.nrrd"));
  const int width = 800, height = 600, status_rows = 45;  // the status line and its panel
  // The columns the boxes span, as a share of the window's width.
  auto spanned = [&](const std::string& scale) {
    const std::string name = scale == "life" ? "life" : "fill";
    std::ofstream(dir / (name + ".scene.yaml"))
        << "osteon_scene_script: 1\ntitle: \"filled\"\nbones: {labels: blocks.seg.nrrd}\n"
        << "display: {size: " << width << "x" << height << "}\nscale: " << scale << "\nstep_list: false\n"
        << "steps:\n  - screenshot: " << name << ".png\n";
    const test::CommandResult run =
        osteon("run --headless " + (dir / (name + ".scene.yaml")).string() + " -o " + (dir / "out").string());
    EXPECT_EQ(run.exit_code, 0) << run.output;
    const auto image = osgDB::readRefImageFile((dir / "out" / (name + ".png")).string());
    if (!image) return -1.0;
    int x0 = image->s(), x1 = -1;
    for (int y = status_rows; y < image->t(); ++y)
      for (int x = 0; x < image->s(); ++x)
        if (!background(image->data(x, y))) x0 = std::min(x0, x), x1 = std::max(x1, x);
    return x1 < x0 ? 0.0 : static_cast<double>(x1 - x0 + 1) / image->s();
  };
  const double half = spanned("{fill: 0.5}"), most = spanned("{fill: 0.9}"), life = spanned("life");
  std::printf("the boxes span %.3f of the window at fill 0.5, %.3f at 0.9, %.3f at life size\n", half, most, life);
  EXPECT_NEAR(half, 0.5, 0.03);
  EXPECT_NEAR(most, 0.9, 0.04);
  EXPECT_LT(life, 0.8 * most) << "fill looks like life";
}

}  // namespace
}  // namespace osteon
