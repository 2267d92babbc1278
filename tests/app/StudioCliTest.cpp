// osteon studio as a user meets it today: a script run on a small phantom into a
// session file, the session reopened where it was left, and refused on another CT.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <osgDB/ReadFile>

#include "CliRunner.h"
#include "io/LabelVolumeIO.h"
#include "support/TempDir.h"

namespace osteon::app {
namespace {

using test::CommandResult;
using test::osteon;

TEST(StudioCli, AScriptedSessionIsSavedAfterEveryStepAndReopensOnlyOnItsOwnCt) {
  test::TempDir dir;
  const std::string d = dir.path().string();
  ASSERT_EQ(osteon("phantom -q --size 180,180,106 -o " + d).exit_code, 0);
  std::ofstream(dir / "ui.studio.json") << R"({"osteon_studio_script": 1, "steps": [
      {"do": "find_seeds"},
      {"do": "accept_near", "at_lps_mm": [-7.4, -11.6, 20.8], "radius_mm": 20, "bone": "femur"},
      {"do": "accept_near", "at_lps_mm": [-2.5, -14.9, -25.8], "radius_mm": 30, "bone": "tibia"},
      {"do": "segment"},
      {"do": "set_crosshair", "at_lps_mm": [0, 0, -10]},
      {"do": "save_slices", "path": ")" + d + R"(/slices"},
      {"do": "save_labels", "path": ")" + d + R"(/studio.seg.nrrd"}]})";
  const std::string session = d + "/knee.session.json";
  const CommandResult run = osteon("studio " + d + "/knee.nrrd --script " + d + "/ui.studio.json --session " + session);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  for (const char* line : {"step 1 (find_seeds): find seeds: ", "step 2 (accept_near): accept ", " seeds into femur",
                           "step 4 (segment): segment: 2 bones, ", "step 7 (save_labels): saved 2 bones to "})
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
  const CommandResult reopened = osteon("studio --session " + session);
  ASSERT_EQ(reopened.exit_code, 0) << reopened.output;
  EXPECT_NE(reopened.output.find("reopened after 4 actions"), std::string::npos) << reopened.output;
  EXPECT_NE(reopened.output.find("4 steps to undo"), std::string::npos) << reopened.output;  // the undo history too
  // Another scan at the session's path: refused by name, exit 2.
  ASSERT_EQ(osteon("phantom -q --size 180,180,106 --seed 7 -o " + d + "/other").exit_code, 0);
  std::filesystem::copy_file(d + "/other/knee.nrrd", d + "/knee.nrrd",
                             std::filesystem::copy_options::overwrite_existing);
  const CommandResult refused = osteon("studio --session " + session);
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_NE(refused.output.find(session + ": its CT "), std::string::npos) << refused.output;
  EXPECT_NE(refused.output.find("has changed since the session was saved"), std::string::npos) << refused.output;
}

}  // namespace
}  // namespace osteon::app
