// osteon run: every shipped scene headless (Xvfb + Mesa) with exit 0; the
// fracture lesson's checks fail (exit 3, naming the fragment) without its
// reduction steps, its pictures red before and not after; the CAVE demo's knee
// fills its front wall and shows on another; the stereo-monitor demo's parallax;
// bad scripts exit 2 with one line naming the step.

#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <regex>

#include <osgDB/ReadFile>

#include "CliRunner.h"
#include "RenderTestSupport.h"
#include "common/TextFile.h"
#include "support/TempDir.h"

namespace osteon {
namespace {

using test::CommandResult;
using test::osteon;

const std::filesystem::path kScenes = std::filesystem::path(OSTEON_CONFIG_DIR) / "scenes";

// Every shipped scene is run once, headless, into one folder each: the tests
// below look at what they wrote.
class SceneRender : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    if (!std::getenv("DISPLAY")) return;
    dir_ = new test::TempDir;
    for (const auto& entry : std::filesystem::directory_iterator(kScenes)) {
      const std::string name = entry.path().filename().string();
      const std::string stem = name.substr(0, name.find('.'));
      (*runs_)[stem] = osteon("run --headless " + entry.path().string() + " -o " + (dir_->path() / stem).string());
    }
  }
  static void TearDownTestSuite() { delete dir_; }
  static std::filesystem::path out(const std::string& scene) { return dir_->path() / scene; }
  static const CommandResult& result(const std::string& scene) { return runs_->at(scene); }

  static test::TempDir* dir_;
  static std::map<std::string, CommandResult>* runs_;
};
test::TempDir* SceneRender::dir_ = nullptr;
std::map<std::string, CommandResult>* SceneRender::runs_ = new std::map<std::string, CommandResult>;

osg::ref_ptr<osg::Image> image(const std::filesystem::path& png) {
  osg::ref_ptr<osg::Image> i = osgDB::readRefImageFile(png.string());
  EXPECT_TRUE(i) << png;
  return i;
}

// Pixels exactly the overlap red (it is drawn unlit).
int redPixels(const osg::Image& i) {
  int n = 0;
  for (int y = 0; y < i.t(); ++y)
    for (int x = 0; x < i.s(); ++x) {
      const unsigned char* p = i.data(x, y);
      n += p[0] == 255 && p[1] == 0 && p[2] == 0;
    }
  return n;
}

// Pixels unlike the background (0.12, 0.13, 0.16) in columns [x0, x1), rows [y0, y1) from the bottom.
int drawn(const osg::Image& i, int x0, int x1, int y0, int y1, double* mean_x = nullptr) {
  int n = 0;
  double sum = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      const unsigned char* p = i.data(x, y);
      if (std::abs(p[0] - 31) + std::abs(p[1] - 33) + std::abs(p[2] - 41) < 24) continue;
      if (p[0] + p[1] + p[2] == 0) continue;  // a letterbox bar (the side walls are square)
      ++n;
      sum += x - x0;
    }
  if (mean_x) *mean_x = n ? sum / n : 0;
  return n;
}

TEST_F(SceneRender, EveryShippedSceneRunsHeadlessAndItsChecksHold) {
  OSTEON_REQUIRE_DISPLAY();
  ASSERT_GE(runs_->size(), 4u);
  for (const auto& [scene, r] : *runs_) {
    EXPECT_EQ(r.exit_code, 0) << scene << ":\n" << r.output;
    EXPECT_EQ(r.output.find("CHECK FAILS"), std::string::npos) << scene << ":\n" << r.output;
    EXPECT_NE(r.output.find("checks hold"), std::string::npos) << scene << ":\n" << r.output;
  }
}

TEST_F(SceneRender, TheFractureLessonShowsTheOverlapBeforeTheReductionAndNoneAfter) {
  OSTEON_REQUIRE_DISPLAY();
  ASSERT_EQ(result("fracture-reduction").exit_code, 0) << result("fracture-reduction").output;
  const osg::ref_ptr<osg::Image> before = image(out("fracture-reduction") / "1-displaced.png");
  const osg::ref_ptr<osg::Image> after = image(out("fracture-reduction") / "2-reduced.png");
  ASSERT_TRUE(before && after);
  const int red_before = redPixels(*before), red_after = redPixels(*after);
  RecordProperty("red_pixels_before", red_before);
  RecordProperty("red_pixels_after", red_after);
  EXPECT_GT(red_before, 500);
  EXPECT_EQ(red_after, 0);
  EXPECT_NE(result("fracture-reduction").output.find("tibia-lateral-fragment 0 mm and 0° from 'truth'"),
            std::string::npos);
}

TEST_F(SceneRender, WithoutItsReductionStepsTheLessonExits3NamingTheFragments) {
  OSTEON_REQUIRE_DISPLAY();
  auto text = readTextFile(kScenes / "fracture-reduction.scene.yaml");
  ASSERT_TRUE(text);
  // The same lesson without the steps that reduce the fragments (its bones are a phantom: no paths to keep).
  const std::string unreduced = std::regex_replace(*text, std::regex(".*headless_only: true.*\n"), "");
  ASSERT_NE(unreduced, *text);
  const std::filesystem::path copy = dir_->path() / "unreduced.scene.yaml";
  std::ofstream(copy) << unreduced;
  const CommandResult r = osteon("run --headless " + copy.string() + " -o " + (dir_->path() / "unreduced").string());
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("CHECK FAILS: step 14 (check): tibia-lateral-fragment"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("tibia-medial-fragment"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("(asked within 0.5 mm and 1°)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("CHECK FAILS: step 15 (check): tibia–tibia-lateral-fragment overlap"), std::string::npos)
      << r.output;
}

TEST_F(SceneRender, TheTourNamesTheBonesAndShowsATrueSizeRuler) {
  OSTEON_REQUIRE_DISPLAY();
  const osg::ref_ptr<osg::Image> shot = image(out("knee-tour") / "1-bones.png");
  ASSERT_TRUE(shot);
  // The ruler: white lines across the band between the bones and the caption.
  int white_columns = 0;
  for (int x = 0; x < shot->s(); ++x) {
    bool white = false;
    for (int y = 90; y < 160 && !white; ++y) {
      const unsigned char* p = shot->data(x, y);
      white = p[0] == 255 && p[1] == 255 && p[2] == 255;
    }
    white_columns += white;
  }
  RecordProperty("ruler_columns", white_columns);
  EXPECT_GT(white_columns, 300);  // 100 mm at the tour's view: about 470 px
}

TEST_F(SceneRender, TheCaveDemosKneeFillsTheFrontWallAndShowsOnAnother) {
  OSTEON_REQUIRE_DISPLAY();
  const osg::ref_ptr<osg::Image> cave = image(out("cave-demo") / "cave.png");
  ASSERT_TRUE(cave);
  ASSERT_EQ(cave->s(), 2400);                      // four 600 × 450 walls, each in its 3000 × 2250 mm aspect
  const int wall = cave->s() / 4, text_rows = 80;  // the caption and status line lie below this row
  const double front = double(drawn(*cave, 0, wall, text_rows, cave->t())) / (wall * (cave->t() - text_rows));
  RecordProperty("front_wall_fraction", std::to_string(front));
  EXPECT_GE(front, 0.25);
  int other_walls = 0;
  for (int w = 1; w < 4; ++w) {
    const int n = drawn(*cave, w * wall, (w + 1) * wall, 0, cave->t() - 30);  // below the wall's name
    RecordProperty("wall" + std::to_string(w) + "_pixels", n);
    other_walls += n > 200;
  }
  EXPECT_GE(other_walls, 1);
}

TEST_F(SceneRender, TheStereoMonitorDemoShowsParallax) {
  OSTEON_REQUIRE_DISPLAY();
  const osg::ref_ptr<osg::Image> stereo = image(out("stereo-monitor-demo") / "stereo.png");
  ASSERT_TRUE(stereo);
  const int half = stereo->s() / 2, y0 = stereo->t() / 4, y1 = stereo->t() * 3 / 4;  // between the texts
  double left = 0, right = 0;
  EXPECT_GT(drawn(*stereo, 0, half, y0, y1, &left), 1000);
  EXPECT_GT(drawn(*stereo, half, stereo->s(), y0, y1, &right), 1000);
  RecordProperty("parallax_px", std::to_string(left - right));
  // The knee stands in front of the screen: the left eye's image lies right of the right eye's.
  EXPECT_GT(left - right, 2);
}

TEST(SceneCli, BadScriptsExit2WithOneLineNamingTheStep) {
  test::TempDir dir;
  const std::string header = "osteon_scene_script: 1\nbones: {phantom: {}}\n";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"steps:\n  - caption: a\n  - move: {bone: femur, by: [1, 0, 0]}\n", "step 2 (move)"},
      {"steps:\n  - caption: a\n  - highlight: tibbia\n", "step 2 (highlight): no bone named 'tibbia'"},
      {"steps:\n  - check: {distance: [femur, radius], max_mm: 2}\n", "step 1 (check): no bone named 'radius'"},
      {"steps:\n  - unlock: femur\n", "step 1 (unlock): 'femur' is not locked here"},
      {"steps:\n  - caption: [a\n", "not valid YAML"},
  };
  for (const auto& [steps, expected] : cases) {
    const std::filesystem::path script = dir.path() / "bad.scene.yaml";
    std::ofstream(script) << header << steps;
    const CommandResult r = osteon("-q run --headless " + script.string() + " -o " + (dir.path() / "out").string());
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find(expected), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(script.string()), std::string::npos) << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  }
}

}  // namespace
}  // namespace osteon
