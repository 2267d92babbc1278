// osteon studio as a user meets it today: a script run on a small phantom into a
// session file, the session (and its view) reopened where it was left, and refused on another CT.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <osgDB/ReadFile>

#include "CliRunner.h"
#include "RenderTestSupport.h"
#include "io/LabelVolumeIO.h"
#include "support/TempDir.h"

namespace osteon::app {
namespace {

using test::CommandResult;
using test::osteon;

// A small phantom (1 mm voxels) in `dir`, and a script there that finds seeds,
// accepts femur and tibia, segments, then takes `more_steps` (JSON, each after a comma).
void writePhantomAndScript(const test::TempDir& dir, const std::string& more_steps) {
  ASSERT_EQ(osteon("phantom -q --size 180,180,106 -o " + dir.path().string()).exit_code, 0);
  std::ofstream(dir / "ui.studio.json") << R"({"osteon_studio_script": 1, "steps": [
      {"do": "find_seeds"},
      {"do": "accept_near", "at_lps_mm": [-7.4, -11.6, 20.8], "radius_mm": 20, "bone": "femur"},
      {"do": "accept_near", "at_lps_mm": [-2.5, -14.9, -25.8], "radius_mm": 30, "bone": "tibia"},
      {"do": "segment"}, )" + more_steps + "]}";
}

TEST(StudioCli, AScriptedSessionIsSavedAfterEveryStepAndReopensOnlyOnItsOwnCt) {
  test::TempDir dir;
  const std::string d = dir.path().string();
  writePhantomAndScript(dir, R"(
      {"do": "set_crosshair", "at_lps_mm": [0, 0, -10]},
      {"do": "set_window", "preset": "soft_tissue"},
      {"do": "save_slices", "path": ")" +
                                 d + R"(/slices"},
      {"do": "save_labels", "path": ")" +
                                 d + R"(/studio.seg.nrrd"})");
  const std::string session = d + "/knee.session.json";
  const CommandResult run = osteon("studio " + d + "/knee.nrrd --script " + d + "/ui.studio.json --session " + session);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  for (const char* line : {"step 1 (find_seeds): find seeds: ", "step 2 (accept_near): accept ", " seeds into femur",
                           "step 4 (segment): segment: 2 bones, ", "step 8 (save_labels): saved 2 bones to "})
    EXPECT_NE(run.output.find(line), std::string::npos) << line << " missing from:\n" << run.output;
  // The slice views, one pixel a millimetre across (106 slices of 0.993 mm: 105 rows).
  for (const auto& [view, height] : {std::pair{"axial", 180}, std::pair{"coronal", 105}, std::pair{"sagittal", 105}}) {
    osg::ref_ptr<osg::Image> slice = osgDB::readImageFile(d + "/slices-" + view + ".png");
    ASSERT_TRUE(slice) << view;
    EXPECT_EQ(slice->s(), 180) << view;
    EXPECT_EQ(slice->t(), height) << view;
  }
  auto labels = io::readLabelVolume(d + "/studio.seg.nrrd");
  ASSERT_TRUE(labels) << labels.error().message;
  ASSERT_EQ(labels->table.labels.size(), 2u);
  EXPECT_EQ(labels->table.labels[0].name, "femur");

  // Reopened from the session alone (it names its CT): the four actions replayed.
  // (An empty script: without one the window opens.)
  std::ofstream(dir / "nothing.studio.json") << R"({"osteon_studio_script": 1, "steps": []})";
  const std::string no_steps = " --script " + d + "/nothing.studio.json";
  const CommandResult reopened = osteon("studio --session " + session + no_steps);
  ASSERT_EQ(reopened.exit_code, 0) << reopened.output;
  EXPECT_NE(reopened.output.find("reopened after 4 actions"), std::string::npos) << reopened.output;
  EXPECT_NE(reopened.output.find("4 steps to undo"), std::string::npos) << reopened.output;  // the undo history too
  // and the view where the script left it
  EXPECT_NE(reopened.output.find("the view at LPS (0.0, 0.0, -10.0) mm, window 400, level 40 HU"), std::string::npos)
      << reopened.output;
  // Another scan at the session's path: refused by name, exit 2.
  ASSERT_EQ(osteon("phantom -q --size 180,180,106 --seed 7 -o " + d + "/other").exit_code, 0);
  std::filesystem::copy_file(d + "/other/knee.nrrd", d + "/knee.nrrd",
                             std::filesystem::copy_options::overwrite_existing);
  const CommandResult refused = osteon("studio --session " + session + no_steps);
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_NE(refused.output.find(session + ": its CT "), std::string::npos) << refused.output;
  EXPECT_NE(refused.output.find("has changed since the session was saved"), std::string::npos) << refused.output;
}

// A session file that cannot be read does not block its CT: it is moved aside, said,
// and the CT opens with a new session (saved after the first action).
TEST(StudioCli, AnUnreadableSessionIsMovedAsideAndTheCtOpensFresh) {
  test::TempDir dir;
  const std::string d = dir.path().string();
  ASSERT_EQ(osteon("phantom -q --size 96,96,40 -o " + d).exit_code, 0);
  std::ofstream(dir / "knee.session.json") << R"({"osteon_studio_session": 1, "ct": )";
  std::ofstream(dir / "look.studio.json") << R"({"osteon_studio_script": 1, "steps": [
      {"do": "set_crosshair", "at_lps_mm": [0, 0, 0]}]})";
  const CommandResult r =
      osteon("studio " + d + "/knee.nrrd --session " + d + "/knee.session.json --script " + d + "/look.studio.json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("knee.session.json: not valid JSON"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(": moved aside to " + d + "/knee.session.json.corrupt-"), std::string::npos) << r.output;
  size_t aside = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir.path()))
    aside += entry.path().filename().string().rfind("knee.session.json.corrupt-", 0) == 0;
  EXPECT_EQ(aside, 1u);
  const CommandResult reopened =
      osteon("studio --session " + d + "/knee.session.json --script " + d + "/look.studio.json");
  EXPECT_EQ(reopened.exit_code, 0) << reopened.output;  // the new session names its CT
  EXPECT_NE(reopened.output.find("reopened after 0 actions"), std::string::npos) << reopened.output;

  // Without a CT to fall back on, the unreadable session is an error that says so, and stays.
  std::ofstream(dir / "broken.session.json") << "{";
  const CommandResult alone =
      osteon("studio --session " + d + "/broken.session.json --script " + d + "/look.studio.json");
  EXPECT_EQ(alone.exit_code, 2) << alone.output;
  EXPECT_NE(alone.output.find("give the CT as INPUT"), std::string::npos) << alone.output;
  EXPECT_TRUE(std::filesystem::exists(dir / "broken.session.json"));
}

// A save cut off by a kill leaves a half-written ".NAME.partial-PID-N.EXT" beside its
// target: the next start removes those of the studio's files whose process is gone,
// and says so; another program's, a living process's and other names stay.
TEST(StudioCli, HalfWrittenFilesOfAKilledSaveAreRemovedOnTheNextStart) {
  test::TempDir dir;
  const std::string d = dir.path().string();
  ASSERT_EQ(osteon("phantom -q --size 96,96,40 -o " + d).exit_code, 0);
  std::ofstream(dir / "look.studio.json") << R"({"osteon_studio_script": 1, "steps": [
      {"do": "set_crosshair", "at_lps_mm": [0, 0, 0]}]})";
  const std::string dead = ".knee.partial-999999999-0.seg.nrrd";  // no such process
  const std::string living = ".knee.partial-" + std::to_string(::getpid()) + "-3.session.json";
  for (const std::string& name : {dead, living, std::string(".other.partial-999999999-0.seg.nrrd")})
    std::ofstream(dir / name) << "";
  const CommandResult r = osteon("studio " + d + "/knee.nrrd --script " + d + "/look.studio.json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir / dead));
  EXPECT_NE(r.output.find(dead + ": half written when its save was cut off; removed"), std::string::npos) << r.output;
  EXPECT_TRUE(std::filesystem::exists(dir / living));
  EXPECT_TRUE(std::filesystem::exists(dir / ".other.partial-999999999-0.seg.nrrd"));
}

// --screenshot: the window drawn once after opening (here: no script), then exit;
// a folder that does not exist is refused before the CT is read.
TEST(StudioCli, ScreenshotDrawsTheWindowOnceAndABadFolderIsRefusedFirst) {
  OSTEON_REQUIRE_DISPLAY();
  test::TempDir dir;
  const std::string d = dir.path().string();
  ASSERT_EQ(osteon("phantom -q --size 120,120,70 -o " + d).exit_code, 0);
  const CommandResult shot = osteon("studio " + d + "/knee.nrrd --screenshot " + d + "/shot.png");
  ASSERT_EQ(shot.exit_code, 0) << shot.output;
  EXPECT_NE(shot.output.find("wrote " + d + "/shot.png"), std::string::npos) << shot.output;
  osg::ref_ptr<osg::Image> image = osgDB::readImageFile(d + "/shot.png");
  ASSERT_TRUE(image);
  EXPECT_EQ(image->s(), 1280);
  EXPECT_EQ(image->t(), 960);
  // The axial view (top left) shows the CT: bright bone among darker pixels.
  int bright = 0;
  for (int y = 480; y < 960; y += 4)
    for (int x = 0; x < 640; x += 4) bright += image->data(x, y)[0] > 200;
  EXPECT_GT(bright, 50);

  const CommandResult refused = osteon("studio " + d + "/knee.nrrd --screenshot " + d + "/no/such/shot.png");
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_NE(refused.output.find("--screenshot " + d + "/no/such/shot.png: the folder " + d + "/no/such does not exist"),
            std::string::npos)
      << refused.output;
  EXPECT_EQ(refused.output.find("knee.nrrd: "), std::string::npos) << "the CT was read first:\n" << refused.output;
}

// The studio's window, four-up as 3D Slicer lays a scan out: the slice views show
// exactly the slice images (window/level, labels, seeds), and the 3D view the bones.
TEST(StudioCli, TheWindowShowsTheSliceViewsAndTheBonesIn3d) {
  OSTEON_REQUIRE_DISPLAY();
  test::TempDir dir;
  const std::string d = dir.path().string();
  writePhantomAndScript(dir, R"(
      {"do": "set_crosshair", "at_lps_mm": [0, 5, -20]},
      {"do": "save_slices", "path": ")" +
                                 d + R"(/slices"},
      {"do": "screenshot", "path": ")" +
                                 d + R"(/window.png"})");
  const CommandResult run = osteon("studio " + d + "/knee.nrrd --script " + d + "/ui.studio.json");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  osg::ref_ptr<osg::Image> window = osgDB::readImageFile(d + "/window.png");
  osg::ref_ptr<osg::Image> axial = osgDB::readImageFile(d + "/slices-axial.png");
  ASSERT_TRUE(window && axial);
  ASSERT_EQ(window->s(), 1280);
  ASSERT_EQ(window->t(), 960);
  // The axial view fills the top-left quarter (640 × 480) with its square image,
  // letterboxed: each of its 180 × 180 pixels is 480/180 window pixels wide.
  // Osg images count rows from the bottom: the top-left quarter is rows 480..959.
  const double scale = 480.0 / 180;
  int same = 0, checked = 0;
  for (int row = 10; row < 180; row += 17)
    for (int column = 10; column < 180; column += 17) {
      const int x = static_cast<int>(80 + (column + 0.5) * scale), y = static_cast<int>(480 + (row + 0.5) * scale);
      const unsigned char* w = window->data(static_cast<unsigned>(x), static_cast<unsigned>(y));
      const unsigned char* a = axial->data(static_cast<unsigned>(column), static_cast<unsigned>(row));
      ++checked;
      same += std::abs(w[0] - a[0]) <= 1 && std::abs(w[1] - a[1]) <= 1 && std::abs(w[2] - a[2]) <= 1;
    }
  EXPECT_EQ(same, checked);
  // The 3D view (top right) shows the bones in their colours: coloured pixels, not grey.
  int coloured = 0;
  for (int y = 480; y < 960; ++y)
    for (int x = 640; x < 1280; ++x) {
      const unsigned char* p = window->data(static_cast<unsigned>(x), static_cast<unsigned>(y));
      coloured += std::abs(p[0] - p[2]) > 40;
    }
  EXPECT_GT(coloured, 5000);
}

// Pure doubt-colour pixels (osgkit::kDoubtColour) in an image, in columns [x0, x1) and rows [y0, y1).
int doubtPixels(const osg::Image& image, int x0, int x1, int y0, int y1) {
  int n = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      const unsigned char* p = image.data(static_cast<unsigned>(x), static_cast<unsigned>(y));
      n += p[0] == 255 && p[1] == 0 && p[2] == 255;
    }
  return n;
}

// Confidence in the window: the slices hatch the doubtful voxels in the doubt
// colour, as the saved slice images do, from the step that computed it.
TEST(StudioCli, ConfidenceHatchesTheDoubtfulVoxelsOnTheSlicesInTheWindow) {
  OSTEON_REQUIRE_DISPLAY();
  test::TempDir dir;
  const std::string d = dir.path().string();
  writePhantomAndScript(dir, R"(
      {"do": "set_crosshair", "at_lps_mm": [0, 5, -20]},
      {"do": "save_slices", "path": ")" +
                                 d + R"(/before"},
      {"do": "confidence"},
      {"do": "save_slices", "path": ")" +
                                 d + R"(/after"},
      {"do": "screenshot", "path": ")" +
                                 d + R"(/window.png"})");
  // At the paper's fixed thresholds (the scan's own put the outline at its edges' half-maximum, where
  // moving them changes little) the outline moves with the threshold.
  const CommandResult run =
      osteon("studio " + d + "/knee.nrrd --set segmentation.thresholds=fixed --script " + d + "/ui.studio.json");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("step 7 (confidence): confidence of 2 bones from 5 runs: the lowest "), std::string::npos)
      << run.output;
  int before = 0, after = 0;
  for (const char* view : {"axial", "coronal", "sagittal"}) {
    osg::ref_ptr<osg::Image> b = osgDB::readImageFile(d + "/before-" + view + ".png");
    osg::ref_ptr<osg::Image> a = osgDB::readImageFile(d + "/after-" + view + ".png");
    ASSERT_TRUE(b && a) << view;
    before += doubtPixels(*b, 0, b->s(), 0, b->t());
    after += doubtPixels(*a, 0, a->s(), 0, a->t());
  }
  EXPECT_GT(after - before, 50) << "the tibia's and femur's doubtful outline, hatched";
  // The window's three slice views show them too, each slice pixel a few window pixels wide.
  osg::ref_ptr<osg::Image> window = osgDB::readImageFile(d + "/window.png");
  ASSERT_TRUE(window);
  EXPECT_GT(doubtPixels(*window, 0, window->s(), 0, window->t()), after);
}

}  // namespace
}  // namespace osteon::app
