// The editing model without OpenSceneGraph: gestures, commands, undo and redo,
// selection, placements and measurements as a scene file holds them, and what
// observers are told.
#include <gtest/gtest.h>

#include <cmath>

#include "editing/BoneEditor.h"

namespace osteon::editing {
namespace {

Pose shiftedBy(double x, double y = 0, double z = 0) { return {kIdentity3, {x, y, z}}; }

Pose turnedAboutZ(double degrees, const Vec3& translation) {
  const double a = degrees * M_PI / 180, c = std::cos(a), s = std::sin(a);
  return {Mat3{{{c, -s, 0}, {s, c, 0}, {0, 0, 1}}}, translation};
}

struct Recorder : EditorObserver {
  std::vector<std::vector<size_t>> poses;
  std::vector<std::optional<size_t>> selections;
  int history = 0;
  void posesChanged(const std::vector<size_t>& bones) override { poses.push_back(bones); }
  void selectionChanged(std::optional<size_t> bone) override { selections.push_back(bone); }
  void historyChanged() override { ++history; }
};

class BoneEditorTest : public ::testing::Test {
 protected:
  BoneEditor editor{{{"femur", {0, 0, 100}}, {"tibia", {0, 0, -100}}, {"patella", {0, -40, 0}}}};
  Recorder told;
  void SetUp() override { editor.addObserver(told); }
  void TearDown() override { editor.removeObserver(told); }
};

TEST_F(BoneEditorTest, AGestureIsOneUndoStepFromWhereItBegan) {
  editor.beginMove(1);
  for (double x : {1.0, 2.0, 3.5}) editor.updateMove(shiftedBy(x));
  EXPECT_EQ(editor.history().undoCount(), 0u);  // nothing recorded while it lasts
  EXPECT_EQ(editor.pose(1).translation_mm[0], 3.5);
  editor.finishMove();
  EXPECT_EQ(editor.history().undoCount(), 1u);
  EXPECT_FALSE(editor.moving());

  ASSERT_TRUE(editor.undo());
  EXPECT_EQ(editor.pose(1).translation_mm, (Vec3{0, 0, 0}));
  ASSERT_TRUE(editor.redo());
  EXPECT_EQ(editor.pose(1).translation_mm[0], 3.5);
  EXPECT_FALSE(editor.redo());
  EXPECT_EQ(told.poses.size(), 5u);  // three updates, the undo, the redo
  EXPECT_EQ(told.poses.back(), (std::vector<size_t>{1}));
}

TEST_F(BoneEditorTest, ACancelledGestureGoesBackAndRecordsNothing) {
  editor.beginMove(0);
  editor.updateMove(shiftedBy(7));
  editor.cancelMove();
  EXPECT_EQ(editor.pose(0).translation_mm, (Vec3{0, 0, 0}));
  EXPECT_EQ(editor.history().undoCount(), 0u);
  EXPECT_FALSE(editor.undo());
}

TEST_F(BoneEditorTest, AGestureThatEndsWhereItBeganIsNotAStep) {
  editor.beginMove(0);
  editor.updateMove(shiftedBy(4));
  editor.updateMove(shiftedBy(0));
  editor.finishMove();
  EXPECT_EQ(editor.history().undoCount(), 0u);
}

TEST_F(BoneEditorTest, UndoingDuringAGestureFinishesItFirst) {
  editor.beginMove(2);
  editor.updateMove(shiftedBy(0, 5));
  ASSERT_TRUE(editor.undo());  // the gesture, recorded then undone
  EXPECT_EQ(editor.pose(2).translation_mm, (Vec3{0, 0, 0}));
  EXPECT_FALSE(editor.moving());
  EXPECT_EQ(editor.history().redoCount(), 1u);
}

TEST_F(BoneEditorTest, ResetAllIsOneStepAndItsUndoPutsEveryBoneBack) {
  editor.perform({"place", {{0, Pose{}, shiftedBy(1)}, {1, Pose{}, turnedAboutZ(30, {0, 2, 0})}}});
  editor.select(2);
  editor.moveSelected(shiftedBy(0, 0, 3));
  ASSERT_EQ(editor.history().undoCount(), 2u);
  const std::vector<Pose> placed = editor.poses();

  editor.resetAll();
  for (size_t b = 0; b < 3; ++b) EXPECT_TRUE(samePose(editor.pose(b), Pose{})) << b;
  EXPECT_EQ(editor.history().undoCount(), 3u);
  ASSERT_TRUE(editor.undo());
  for (size_t b = 0; b < 3; ++b) EXPECT_TRUE(samePose(editor.pose(b), placed[b])) << b;

  editor.resetSelected();  // the patella only
  EXPECT_TRUE(samePose(editor.pose(2), Pose{}));
  EXPECT_TRUE(samePose(editor.pose(1), placed[1]));
  EXPECT_EQ(editor.history().redoCount(), 0u);  // a new step forgets what could be redone
}

TEST_F(BoneEditorTest, ACommandsInverseSwapsEachMove) {
  const PoseCommand command{"two", {{0, shiftedBy(1), shiftedBy(2)}, {2, shiftedBy(3), shiftedBy(4)}}};
  const PoseCommand inverse = command.inverse();
  ASSERT_EQ(inverse.moves().size(), 2u);
  EXPECT_EQ(inverse.moves()[1].bone, 2u);
  EXPECT_EQ(inverse.moves()[1].before.translation_mm[0], 4);
  EXPECT_EQ(inverse.moves()[1].after.translation_mm[0], 3);
  EXPECT_EQ(inverse.label(), "two");
}

TEST_F(BoneEditorTest, TheCentreFollowsThePoseAndTheVersionEveryChange) {
  const uint64_t before = editor.posesVersion();
  editor.perform({"turn", {{0, Pose{}, turnedAboutZ(90, {1, 0, 0})}}});
  EXPECT_GT(editor.posesVersion(), before);
  const Vec3 c = editor.centre(0);  // (0, 0, 100) turned about z stays, then moved by x = 1
  EXPECT_NEAR(c[0], 1, 1e-12);
  EXPECT_NEAR(c[1], 0, 1e-12);
  EXPECT_NEAR(c[2], 100, 1e-12);
}

TEST_F(BoneEditorTest, SelectionWrapsAndObserversAreTold) {
  editor.selectNext();
  EXPECT_EQ(editor.selected(), std::optional<size_t>(0));
  editor.select(2);
  editor.selectNext();
  EXPECT_EQ(editor.selected(), std::optional<size_t>(0));
  editor.select(std::nullopt);
  EXPECT_EQ(told.selections, (std::vector<std::optional<size_t>>{0, 2, 0, std::nullopt}));
  editor.moveSelected(shiftedBy(5));  // nothing selected: nothing moves
  EXPECT_EQ(editor.history().undoCount(), 0u);
  EXPECT_EQ(editor.boneNamed("tibia"), std::optional<size_t>(1));
  EXPECT_FALSE(editor.boneNamed("fibula"));
}

TEST_F(BoneEditorTest, PlacementsNameEveryBoneAndUnlistedBonesGoBackAsSegmented) {
  editor.perform({"place", {{0, Pose{}, shiftedBy(1)}, {2, Pose{}, shiftedBy(2)}}});
  const auto placements = editor.placements();
  ASSERT_EQ(placements.size(), 3u);
  EXPECT_EQ(placements[2].name, "patella");
  EXPECT_EQ(placements[2].pose.translation_mm[0], 2);

  ASSERT_TRUE(editor.applyPlacements({{"tibia", shiftedBy(0, 9)}}, "lesson"));
  EXPECT_TRUE(samePose(editor.pose(0), Pose{}));
  EXPECT_TRUE(samePose(editor.pose(1), shiftedBy(0, 9)));
  EXPECT_TRUE(samePose(editor.pose(2), Pose{}));
  ASSERT_TRUE(editor.undo());  // applying them is one step
  EXPECT_TRUE(samePose(editor.pose(2), shiftedBy(2)));
}

TEST_F(BoneEditorTest, AnUnknownBoneRefusesTheWholeListAndChangesNothing) {
  editor.perform({"place", {{0, Pose{}, shiftedBy(1)}}});
  const int history_before = told.history;
  const Status refused =
      editor.applyPlacements({{"tibia", shiftedBy(5)}, {"fibula", shiftedBy(6)}}, "reduction.scene.json");
  ASSERT_FALSE(refused);
  EXPECT_EQ(refused.error().message, "reduction.scene.json: bone 'fibula' is not in this scene");
  EXPECT_TRUE(samePose(editor.pose(0), shiftedBy(1)));
  EXPECT_TRUE(samePose(editor.pose(1), Pose{}));
  EXPECT_EQ(editor.history().undoCount(), 1u);
  EXPECT_EQ(told.history, history_before);
}

TEST_F(BoneEditorTest, SceneContentsCarryThePosesAndMeasurementsAndApplyingThemIsTheSavedState) {
  editor.perform({"place", {{0, Pose{}, turnedAboutZ(17, {1.25, -3, 0.5})}, {2, Pose{}, shiftedBy(0, 0, -2)}}});
  editor.addMeasurement({0, 1, {1, 2, 3}, {4, 5, 6}});
  const SceneFileContents contents = editor.sceneContents();
  ASSERT_EQ(contents.bones.size(), 3u);
  EXPECT_EQ(contents.bones[0].name, "femur");
  EXPECT_TRUE(samePose(contents.bones[0].pose, editor.pose(0)));
  ASSERT_EQ(contents.measurements.size(), 1u);
  EXPECT_EQ(contents.measurements[0].to_bone, "tibia");
  EXPECT_DOUBLE_EQ(contents.measurements[0].distance_mm, editor.distance(editor.measurements()[0]));
  EXPECT_TRUE(editor.hasUnsavedMoves());
  editor.markSaved();
  EXPECT_FALSE(editor.hasUnsavedMoves());

  editor.resetAll();
  editor.clearMeasurements();
  ASSERT_TRUE(editor.applySceneContents(contents, "knee.scene.json"));
  EXPECT_TRUE(samePose(editor.pose(0), contents.bones[0].pose));
  EXPECT_EQ(editor.measurements().size(), 1u);
  EXPECT_FALSE(editor.hasUnsavedMoves());  // what was applied is what is saved

  SceneFileContents stranger = contents;
  stranger.measurements[0].from_bone = "ulna";
  const uint64_t version = editor.posesVersion();
  const Status refused = editor.applySceneContents(stranger, "other.scene.json");
  ASSERT_FALSE(refused);
  EXPECT_EQ(refused.error().message, "other.scene.json: a measurement's bone 'ulna' is not in this scene");
  EXPECT_EQ(editor.posesVersion(), version);  // nothing changes
}

}  // namespace
}  // namespace osteon::editing
