// Saving and loading an editor's placements as a scene file: every pose exactly,
// a bad file changes nothing, and the saved state follows what is on disk.
#include <gtest/gtest.h>

#include <cmath>

#include "PlacementsSaving.h"
#include "support/TempDir.h"

namespace osteon::viewer {
namespace {

using editing::BoneEditor;

Pose shiftedBy(double x, double y = 0, double z = 0) { return {kIdentity3, {x, y, z}}; }

Pose turnedAboutZ(double degrees, const Vec3& translation) {
  const double a = degrees * M_PI / 180, c = std::cos(a), s = std::sin(a);
  return {Mat3{{{c, -s, 0}, {s, c, 0}, {0, 0, 1}}}, translation};
}

class PlacementsSavingTest : public ::testing::Test {
 protected:
  BoneEditor editor{{{"femur", {0, 0, 100}}, {"tibia", {0, 0, -100}}, {"patella", {0, -40, 0}}}};
};

TEST_F(PlacementsSavingTest, SaveAndLoadRoundTripEveryPoseExactly) {
  test::TempDir dir;
  editor.perform({"place", {{0, Pose{}, turnedAboutZ(17, {1.25, -3, 0.5})}, {2, Pose{}, shiftedBy(0, 0, -2)}}});
  const std::vector<Pose> saved = editor.poses();
  ASSERT_TRUE(savePlacements(editor, dir / "knee.scene.json"));

  editor.resetAll();
  ASSERT_TRUE(loadPlacements(editor, dir / "knee.scene.json"));
  for (size_t b = 0; b < 3; ++b) {
    EXPECT_EQ(editor.pose(b).rotation, saved[b].rotation) << b;
    EXPECT_EQ(editor.pose(b).translation_mm, saved[b].translation_mm) << b;
  }

  const uint64_t version = editor.posesVersion();
  const Status missing = loadPlacements(editor, dir / "none.scene.json");
  ASSERT_FALSE(missing);
  EXPECT_NE(missing.error().message.find("none.scene.json"), std::string::npos);
  EXPECT_EQ(editor.posesVersion(), version);  // a bad file changes nothing
}

TEST_F(PlacementsSavingTest, UnsavedMovesAreThoseSinceTheLastSaveOrLoad) {
  test::TempDir dir;
  EXPECT_FALSE(editor.hasUnsavedMoves());  // as segmented
  editor.perform({"move", {{1, Pose{}, shiftedBy(4)}}});
  EXPECT_TRUE(editor.hasUnsavedMoves());
  editor.undo();
  EXPECT_FALSE(editor.hasUnsavedMoves());  // back where it was saved
  editor.redo();
  ASSERT_TRUE(savePlacements(editor, dir / "knee.scene.json"));
  EXPECT_FALSE(editor.hasUnsavedMoves());
  editor.resetAll();
  EXPECT_TRUE(editor.hasUnsavedMoves());
  ASSERT_TRUE(loadPlacements(editor, dir / "knee.scene.json"));
  EXPECT_FALSE(editor.hasUnsavedMoves());
  EXPECT_FALSE(savePlacements(editor, dir / "knee.scene.json" / "x"));  // a failed save saves nothing
  editor.resetAll();
  EXPECT_TRUE(editor.hasUnsavedMoves());
}

}  // namespace
}  // namespace osteon::viewer
