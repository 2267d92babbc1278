// Where the studio keeps its work: --out, beside the CT, or — when the CT's folder
// cannot be written — the user's data folder, said; and Save as… moving the work
// to another folder, every file written there and the session kept there after.
#include <gtest/gtest.h>

#include <cstdlib>

#include "StudioController.h"
#include "WorkPlace.h"
#include "common/WorkFolder.h"
#include "support/SmallKnee.h"
#include "support/TempDir.h"

namespace osteon::studio_app {
namespace {

// XDG_DATA_HOME set for the test's lifetime.
class DataHome {
 public:
  explicit DataHome(const std::filesystem::path& folder) {
    if (const char* old = std::getenv("XDG_DATA_HOME")) old_ = old;
    ::setenv("XDG_DATA_HOME", folder.c_str(), 1);
  }
  ~DataHome() { old_ ? ::setenv("XDG_DATA_HOME", old_->c_str(), 1) : ::unsetenv("XDG_DATA_HOME"); }

 private:
  std::optional<std::string> old_;
};

TEST(WorkPlace, AWritableFolderKeepsTheWorkBesideTheCt) {
  test::TempDir dir;
  auto place = chooseWorkPlace(dir / "knee.nrrd");
  ASSERT_TRUE(place) << place.error().message;
  EXPECT_EQ(place->files.session, dir / "knee.session.json");
  EXPECT_EQ(place->files.labels, dir / "knee.seg.nrrd");
  EXPECT_EQ(place->notice, "");
}

TEST(WorkPlace, OutMakesItsFolderAndNamesTheFilesAfterTheCt) {
  test::TempDir dir;
  auto place = chooseWorkPlace(dir / "ct" / "knee.nii.gz", dir / "work" / "today");
  ASSERT_TRUE(place) << place.error().message;
  EXPECT_TRUE(std::filesystem::is_directory(dir / "work" / "today"));
  EXPECT_EQ(place->files.seeds, dir / "work" / "today" / "knee.mrk.json");
  EXPECT_EQ(place->notice, "");
  test::writeBytes(dir / "a-file", "x");
  auto refused = chooseWorkPlace(dir / "knee.nrrd", dir / "a-file" / "below");
  ASSERT_FALSE(refused);
  EXPECT_NE(refused.error().message.find("--out " + (dir / "a-file" / "below").string() + ": cannot be made"),
            std::string::npos)
      << refused.error().message;
}

// /proc cannot be written, not even by root: the work goes to the data folder, in a
// folder of the CT's name and its path's hash, and the notice says both folders.
TEST(WorkPlace, AReadOnlyFolderSendsTheWorkToTheUsersDataFolderAndSaysWhere) {
  test::TempDir dir;
  const DataHome home(dir / "data");
  ASSERT_FALSE(folderWritable("/proc"));
  auto place = chooseWorkPlace("/proc/scans/knee.nrrd");
  ASSERT_TRUE(place) << place.error().message;
  const std::filesystem::path mine = place->files.session.parent_path();
  EXPECT_EQ(mine.parent_path(), dir / "data" / "osteon");
  EXPECT_EQ(mine.filename().string().rfind("knee-", 0), 0u) << mine;
  EXPECT_TRUE(folderWritable(mine));
  EXPECT_EQ(place->files.labels, mine / "knee.seg.nrrd");
  EXPECT_EQ(place->notice, "/proc/scans is read-only: the session, labels and seeds are saved in " + mine.string());
  auto other = chooseWorkPlace("/proc/other/knee.nrrd");  // a CT of the same name elsewhere: a folder of its own
  ASSERT_TRUE(other);
  EXPECT_NE(other->files.session.parent_path(), mine);
}

// Save as…: the labels, seeds and session written into the folder, which then keeps
// the session after every action; a folder that cannot be written moves nothing.
TEST(WorkPlace, SaveAsWritesEverythingIntoTheFolderWhichKeepsTheWorkFromThen) {
  test::TempDir dir;
  const phantom::KneePhantom& knee = test::smallKnee({96, 96, 32});
  auto opened = studio::StudioSession::open(knee.ct, segmentation::SegmentationParams{});
  ASSERT_TRUE(opened) << opened.error().message;
  StudioView view(knee.ct.geometry);
  StudioController controller(**opened, view,
                              {dir / "knee.seg.nrrd", dir / "knee.mrk.json", dir / "knee.session.json"});
  formats::StudioAction bone = formats::makeAction(formats::StudioActionKind::AddBone);
  bone.bone = "femur";
  controller.request(bone);
  controller.request(formats::makeAction(formats::StudioActionKind::Paint,
                                         knee.interior_seeds.front().points_lps_mm.front(), 4, "femur"));
  controller.saveAllIn(dir / "elsewhere");
  EXPECT_EQ(controller.files().session, dir / "elsewhere" / "knee.session.json") << controller.status();
  for (const char* file : {"knee.seg.nrrd", "knee.mrk.json", "knee.session.json"})
    EXPECT_TRUE(std::filesystem::exists(dir / "elsewhere" / file)) << file << ": " << controller.status();
  const auto size_before = std::filesystem::file_size(dir / "elsewhere" / "knee.session.json");
  controller.request(formats::makeAction(formats::StudioActionKind::Undo));
  EXPECT_GT(std::filesystem::file_size(dir / "elsewhere" / "knee.session.json"), size_before)
      << "the undo was not logged in the new folder's session";
  controller.saveAllIn("/proc/nowhere");
  EXPECT_EQ(controller.status().rfind("Save as: /proc/nowhere cannot be written", 0), 0u) << controller.status();
  EXPECT_EQ(controller.files().session, dir / "elsewhere" / "knee.session.json");
}

}  // namespace
}  // namespace osteon::studio_app
