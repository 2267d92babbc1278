// Where osteon view's window saves the placements (Ctrl+S), driven by real X events
// on an X server of the test's own: in the --out folder when given; in the user's
// data folder, said on opening, when the labels' folder cannot be written (run as
// `nobody` when the test is root, who could write anywhere); never beside the labels then.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <iterator>

#include "CliRunner.h"
#include "XWindowDriver.h"
#include "io/LabelVolumeIO.h"
#include "support/LabelBlocks.h"
#include "support/TempDir.h"

namespace osteon {
namespace {

class ViewerWorkFolder : public ::testing::Test {
 protected:
  void SetUp() override {
    OSTEON_REQUIRE_X_TOOLS();
    std::filesystem::create_directories(labels);
    ASSERT_TRUE(io::writeLabelVolume(test::twoLabelBlocks(), labels / "blocks.seg.nrrd"));
  }
  size_t filesBesideTheLabels() const { return std::distance(std::filesystem::directory_iterator(labels), {}); }
  test::TempDir dir;
  const std::filesystem::path labels = dir / "labels";
};

TEST_F(ViewerWorkFolder, CtrlSSavesThePlacementsInTheOutFolder) {
  const test::PrivateXServer xserver(dir.path(), 800, 600);
  ASSERT_FALSE(xserver.display().empty()) << "Xvfb did not start";
  const test::WindowProcess view(xserver,
                                 std::string(OSTEON_EXECUTABLE) + " view " + (labels / "blocks.seg.nrrd").string() +
                                     " --size 640x480 --out " + (dir / "work").string(),
                                 dir.path());
  ASSERT_FALSE(test::takeKeyboard(xserver, "Osteon", dir / "work" / "blocks.scene.json", view, 50, 50).empty());
  EXPECT_EQ(filesBesideTheLabels(), 1u) << "something was written beside the labels";
  EXPECT_EQ(std::system(xserver.on("xdotool key Escape").c_str()), 0);
  EXPECT_TRUE(test::waitFor([&] { return std::filesystem::exists(dir / "exit.txt"); })) << view.printed();
}

TEST_F(ViewerWorkFolder, LabelsInAReadOnlyFolderHaveTheirPlacementsSavedInTheUsersDataFolder) {
  const test::PrivateXServer xserver(dir.path(), 800, 600);
  ASSERT_FALSE(xserver.display().empty()) << "Xvfb did not start";
  const std::filesystem::path data = dir / "data";
  const test::WindowProcess view(xserver,
                                 test::asUserWhoCannotWrite(labels, data) + OSTEON_EXECUTABLE + " view " +
                                     (labels / "blocks.seg.nrrd").string() + " --size 640x480",
                                 dir.path());
  const std::filesystem::path mine = test::userDataFolderMade(data);  // made before the window opens
  ASSERT_FALSE(mine.empty()) << "no folder in the user's data folder" << view.printed();
  EXPECT_EQ(mine.filename().string().rfind("blocks-", 0), 0u) << mine;
  ASSERT_FALSE(test::takeKeyboard(xserver, "Osteon", mine / "blocks.scene.json", view, 50, 50).empty());
  EXPECT_NE(view.printed().find(labels.string() + " is read-only: the placements are saved in " + mine.string()),
            std::string::npos)
      << view.printed();
  EXPECT_EQ(filesBesideTheLabels(), 1u) << "something was written beside the labels";
  EXPECT_EQ(std::system(xserver.on("xdotool key Escape").c_str()), 0);
  EXPECT_TRUE(test::waitFor([&] { return std::filesystem::exists(dir / "exit.txt"); })) << view.printed();
  test::restoreWrite(labels);
}

}  // namespace
}  // namespace osteon
