// A scene script's run over the editing model, without OpenSceneGraph: animated
// poses, waits, the checks' verdicts on what the bones' poses are, stepping back,
// the user's moves between steps, locks, and the user's part of a lesson.

#include <gtest/gtest.h>

#include "formats/SceneScript.h"
#include "scene/SceneRun.h"
#include "support/AnalyticMeshes.h"

namespace osteon::scene {
namespace {

using formats::WaitFor;

// Two 20 mm cubes, "fixed" at the origin and "loose" 30 mm along x (10 mm apart);
// the placement "home" puts "loose" against "fixed" 2 mm apart.
class SceneRunTest : public ::testing::Test {
 protected:
  SceneRunTest()
      : meshes{test::cubeMesh("fixed", 10), test::cubeMesh("loose", 10, {30, 0, 0})},
        editor({{"fixed", {0, 0, 0}}, {"loose", {30, 0, 0}}}),
        engine(collision::ProximityEngine::create(meshes).value()) {
    placements["segmented"] = {};
    placements["home"] = {{"loose", {kIdentity3, {-8, 0, 0}}}};
  }
  std::unique_ptr<SceneRun> start(const std::string& steps, bool headless) {
    auto script = formats::parseSceneScript(
        "osteon_scene_script: 1\nbones: {meshes: m}\nviews: {front: {from: anterior}}\nsteps:\n" + steps,
        "t.scene.yaml");
    EXPECT_TRUE(script) << script.error().message;
    EXPECT_TRUE(formats::checkSceneScript(*script, {"fixed", "loose"}, {"segmented", "home"}));
    return std::make_unique<SceneRun>(*script, placements, editor, proximityFrom(*engine, editor), headless);
  }
  double looseX() const { return editor.centre(1)[0]; }

  std::vector<TriangleMesh> meshes;
  editing::BoneEditor editor;
  std::unique_ptr<collision::ProximityEngine> engine;
  PlacementSets placements;
};

TEST_F(SceneRunTest, AnAnimatedPoseMovesSmoothlyAndEndsOnItsTarget) {
  auto run = start("  - pose: {bone: loose, to: home, seconds: 2}\n  - caption: there\n", false);
  run->update(0);
  EXPECT_DOUBLE_EQ(looseX(), 30);
  run->update(1);  // half the time: half the way (a smooth step is symmetric)
  EXPECT_NEAR(looseX(), 26, 1e-9);
  EXPECT_EQ(run->current(), 0u);
  run->update(1.5);
  EXPECT_NEAR(looseX(), 22, 1e-9);
  EXPECT_TRUE(run->finished());
  EXPECT_EQ(run->look().caption, "there");
  EXPECT_EQ(editor.history().undoCount(), 0u) << "scripted poses are not the user's undo steps";
}

TEST_F(SceneRunTest, ChecksJudgeDistancesOverlapsAndPoses) {
  auto run = start(
      "  - check: {distance: [fixed, loose], min_mm: 9.9, max_mm: 10.1}\n"
      "  - check: {no_overlap: all}\n"
      "  - check: {pose: loose, target: home, within_mm: 0.5}\n"
      "  - move: {bone: loose, by_mm: [-15, 0, 0]}\n"
      "  - check: {overlap: [fixed, loose]}\n"
      "  - check: {crossing_pairs: [fixed, loose], above: 0}\n"
      "  - check: {distance: [fixed, loose], max_mm: 1}\n",
      true);
  run->update(0);
  ASSERT_TRUE(run->finished());
  const auto& o = run->outcomes();
  ASSERT_EQ(o.size(), 6u);
  EXPECT_TRUE(o.at(1).passed) << o.at(1).message;
  EXPECT_NE(o.at(1).message.find("fixed–loose 10 mm apart"), std::string::npos) << o.at(1).message;
  EXPECT_TRUE(o.at(2).passed) << o.at(2).message;
  EXPECT_FALSE(o.at(3).passed);
  EXPECT_NE(o.at(3).message.find("step 3 (check): loose 8 mm and 0° from 'home'"), std::string::npos)
      << o.at(3).message;
  EXPECT_TRUE(o.at(5).passed) << o.at(5).message;  // 5 mm into each other
  EXPECT_TRUE(o.at(6).passed) << o.at(6).message;
  EXPECT_TRUE(o.at(7).passed) << o.at(7).message;
  EXPECT_EQ(run->failures().size(), 1u);
}

TEST_F(SceneRunTest, RotationsTurnAboutTheBoneOrAPivot) {
  auto run = start(
      "  - rotate: {bone: loose, axis: [0, 0, 1], degrees: 90}\n"
      "  - check: {pose: loose, target: segmented, within_mm: 0.001, within_deg: 89}\n"
      "  - rotate: {bone: loose, axis: [0, 0, 1], degrees: 90, about_mm: [0, 0, 0]}\n",
      true);
  run->update(0);
  EXPECT_FALSE(run->outcomes().at(2).passed);  // its centre stayed, but it turned 90°
  EXPECT_NE(run->outcomes().at(2).message.find("0 mm and 90°"), std::string::npos) << run->outcomes().at(2).message;
  EXPECT_NEAR(editor.centre(1)[0], 0, 1e-9);
  EXPECT_NEAR(editor.centre(1)[1], 30, 1e-9);
}

TEST_F(SceneRunTest, AWindowWaitsForThePressAndAFailedCheckHoldsUntilTheUserFixesIt) {
  auto run = start(
      "  - wait: key\n"
      "  - check: {pose: loose, target: home, within_mm: 0.5}\n"
      "  - caption: done\n",
      false);
  run->update(10);
  EXPECT_TRUE(run->waitingForUser());
  EXPECT_EQ(run->current(), 0u);
  run->press(WaitFor::Key);
  run->update(0);
  EXPECT_EQ(run->current(), 1u);
  EXPECT_TRUE(run->waitingForUser()) << "the check fails and holds the run";
  run->press(WaitFor::Key);  // judged again: still 8 mm off
  EXPECT_EQ(run->current(), 1u);
  // The user moves the bone (a gesture, one undo step) and presses again.
  editor.beginMove(1);
  editor.updateMove({kIdentity3, {-7.8, 0, 0}});
  editor.finishMove();
  run->press(WaitFor::Key);
  run->update(0);
  EXPECT_TRUE(run->finished());
  EXPECT_TRUE(run->outcomes().at(2).passed) << run->outcomes().at(2).message;
  EXPECT_EQ(run->look().caption, "done");
  EXPECT_TRUE(editor.undo()) << "the user's own move is undoable";
  EXPECT_DOUBLE_EQ(looseX(), 30);
}

TEST_F(SceneRunTest, BackGoesToTheLastWaitWithItsPosesAndLook) {
  auto run = start(
      "  - caption: first\n"
      "  - wait: key\n"
      "  - move: {bone: loose, by_mm: [5, 0, 0]}\n"
      "  - hide: fixed\n"
      "  - caption: second\n"
      "  - wait: key\n",
      false);
  run->update(0);
  run->press(WaitFor::Key);
  run->update(0);
  ASSERT_EQ(run->current(), 5u);
  EXPECT_DOUBLE_EQ(looseX(), 35);
  EXPECT_FALSE(run->look().visible[0]);
  run->back();
  run->update(0);
  EXPECT_EQ(run->current(), 1u);
  EXPECT_TRUE(run->waitingForUser());
  EXPECT_DOUBLE_EQ(looseX(), 30);
  EXPECT_TRUE(run->look().visible[0]);
  EXPECT_EQ(run->look().caption, "first");
  run->press(WaitFor::Key);  // and on again, to the same place
  run->update(0);
  EXPECT_EQ(run->current(), 5u);
  EXPECT_DOUBLE_EQ(looseX(), 35);
}

TEST_F(SceneRunTest, TheUsersPartIsLeftToTheUserInAWindowAndDoneHeadless) {
  const std::string steps =
      "  - pose: {bone: loose, to: home, headless_only: true}\n  - check: {pose: all, target: home}\n";
  auto headless = start(steps, true);
  headless->update(0);
  EXPECT_TRUE(headless->failures().empty());
  editor.place({{1, editor.pose(1), Pose{}}});
  auto window = start(steps, false);
  window->update(0);
  EXPECT_DOUBLE_EQ(looseX(), 30);
  EXPECT_TRUE(window->waitingForUser());
  EXPECT_FALSE(window->outcomes().at(2).passed);
}

TEST_F(SceneRunTest, ALockedBoneCannotBeSelectedOrMovedByTheUser) {
  auto run = start("  - lock: fixed\n  - wait: key\n  - unlock: fixed\n", false);
  run->update(0);
  EXPECT_TRUE(editor.locked(0));
  editor.select(0);
  EXPECT_FALSE(editor.selected());
  editor.beginMove(0);
  editor.updateMove({kIdentity3, {5, 0, 0}});
  editor.finishMove();
  EXPECT_DOUBLE_EQ(editor.centre(0)[0], 0);
  editor.selectNext();
  EXPECT_EQ(editor.selected(), 1u) << "Tab passes over a locked bone";
  run->press(WaitFor::Key);
  run->update(0);
  EXPECT_FALSE(editor.locked(0));
}

TEST_F(SceneRunTest, SelectSelectsAsAClickDoes) {
  auto run = start("  - select: loose\n  - wait: key\n  - select: none\n", false);
  run->update(0);
  EXPECT_EQ(editor.selected(), 1u);
  run->press(WaitFor::Key);
  run->update(0);
  EXPECT_EQ(editor.selected(), std::nullopt);
}

TEST_F(SceneRunTest, HeadlessScreenshotsHoldTheRunUntilTaken) {
  auto run = start("  - screenshot: a.png\n  - caption: after\n", true);
  run->update(0);
  ASSERT_TRUE(run->pendingDriverStep());
  EXPECT_EQ(run->pendingDriverStep()->file, "a.png");
  EXPECT_EQ(run->look().caption, "");
  run->update(0);
  EXPECT_FALSE(run->finished());
  run->driverStepDone();
  run->update(0);
  EXPECT_TRUE(run->finished());
}

}  // namespace
}  // namespace osteon::scene
