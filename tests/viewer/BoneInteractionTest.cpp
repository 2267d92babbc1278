// The viewer's event handler driven by synthetic mouse and key events.
#include <gtest/gtest.h>

#include "BoneInteraction.h"
#include "StylusInteraction.h"
#include "ViewerFixtures.h"
#include "ViewerRun.h"
#include "formats/PlacementsFile.h"
#include "osgkit/BoneGraphFollower.h"
#include "support/AnalyticMeshes.h"
#include "support/TempDir.h"

namespace osteon::viewer {
namespace {

using osgGA::GUIEventAdapter;
constexpr int kCtrl = GUIEventAdapter::MODKEY_LEFT_CTRL;
constexpr int kShift = GUIEventAdapter::MODKEY_LEFT_SHIFT;

std::unique_ptr<collision::ProximityEngine> engineFor(const std::vector<TriangleMesh>& bones) {
  auto engine = collision::ProximityEngine::create(bones);
  EXPECT_TRUE(engine);
  return std::move(*engine);
}

class BoneInteractionTest : public ::testing::Test {
 protected:
  // Two cubes of 20 mm, their facing sides 10 mm apart along x.
  std::vector<TriangleMesh> bones{test::cubeMesh("left", 10, {-15, 0, 0}), test::cubeMesh("right", 10, {15, 0, 0})};
  test::TempDir dir;
  osgkit::InteractiveBoneGraph scene{bones};
  editing::BoneEditor editor{osgkit::editedBones(scene)};
  osgkit::BoneGraphFollower follower{editor, scene};
  osgkit::Hud hud{{"left", "right"}, viewerHelpText()};
  collision::ProximityWorker worker{engineFor(bones)};
  osg::ref_ptr<osg::Camera> camera = test::anteriorCamera();
  osg::ref_ptr<BoneInteraction> interaction =
      new BoneInteraction(editor, scene, hud, worker, *camera, dir / "cubes.scene.json");
  test::NoAction action;

  bool send(const osg::ref_ptr<GUIEventAdapter>& event) { return interaction->handle(*event, action); }
  Vec3 ndc(const Vec3& world) { return projectToNdc(world, test::frameOf(*camera)); }
  void click(const Vec3& world) {
    const Vec3 p = ndc(world);
    send(test::mouseEvent(GUIEventAdapter::PUSH, p[0], p[1]));
    send(test::mouseEvent(GUIEventAdapter::RELEASE, p[0], p[1]));
  }
  // Drags with a modifier from one world point to another at the same depth.
  void drag(const Vec3& from, const Vec3& to, int modifiers, int button = GUIEventAdapter::LEFT_MOUSE_BUTTON) {
    const Vec3 a = ndc(from), b = ndc(to);
    EXPECT_TRUE(send(test::mouseEvent(GUIEventAdapter::PUSH, a[0], a[1], button, modifiers)));
    for (double s : {0.25, 0.5, 1.0})
      send(test::mouseEvent(GUIEventAdapter::DRAG, a[0] + s * (b[0] - a[0]), a[1] + s * (b[1] - a[1]), button,
                            modifiers));
    EXPECT_TRUE(send(test::mouseEvent(GUIEventAdapter::RELEASE, b[0], b[1], button, modifiers)));
  }
  const collision::PairProximity& pair() { return interaction->waitForProximity()->report.pairs.at(0); }
};

// The studio's handling view says what its Esc does (back to the studio), osteon view its own.
TEST(ViewerHelp, SaysWhatEscDoesInThisRun) {
  ViewerOptions plain, handling;
  handling.esc_does = "back to the studio";
  EXPECT_NE(helpTextFor(plain).find("Esc  quit"), std::string::npos);
  EXPECT_NE(helpTextFor(handling).find("Esc  back to the studio"), std::string::npos);
  EXPECT_EQ(helpTextFor(handling).find("Esc  quit"), std::string::npos);
}

TEST_F(BoneInteractionTest, ClickingSelectsTheBoneUnderTheCursorAndTheBackgroundNone) {
  click({15, -10, 0});
  EXPECT_EQ(editor.selected(), std::optional<size_t>(1));
  click({0, 0, 50});
  EXPECT_EQ(editor.selected(), std::nullopt);
  EXPECT_TRUE(send(test::keyEvent(GUIEventAdapter::KEY_Tab)));
  EXPECT_EQ(editor.selected(), std::optional<size_t>(0));
  send(test::keyEvent(GUIEventAdapter::KEY_Tab));
  send(test::keyEvent(GUIEventAdapter::KEY_Tab));
  EXPECT_EQ(editor.selected(), std::optional<size_t>(0));  // wraps around
}

TEST_F(BoneInteractionTest, CtrlDragMovesTheGrabbedBoneWithTheCursorAndUndoRedoRestore) {
  // Grab the left cube's front face (off its diagonal, where a ray may slip between triangles).
  drag({-13, -10, -3}, {-8, -10, 0}, kCtrl);
  EXPECT_EQ(editor.selected(), std::optional<size_t>(0));
  const Vec3 t = editor.poses()[0].translation_mm;
  EXPECT_NEAR(t[0], 5, 1e-4);  // events carry float coordinates
  EXPECT_NEAR(t[1], 0, 1e-4);
  EXPECT_NEAR(t[2], 3, 1e-4);
  EXPECT_NEAR(pair().distance_mm, 5, 1e-4);     // the gap closed from 10 to 5 mm
  EXPECT_EQ(editor.history().undoCount(), 1u);  // the whole drag is one step

  EXPECT_TRUE(send(test::keyEvent('z', kCtrl)));
  EXPECT_EQ(editor.poses()[0].translation_mm, (Vec3{0, 0, 0}));
  EXPECT_NEAR(pair().distance_mm, 10, 1e-6);
  EXPECT_TRUE(send(test::keyEvent('y', kCtrl)));
  EXPECT_NEAR(editor.poses()[0].translation_mm[0], 5, 1e-4);
  send(test::keyEvent('z', kCtrl));
  send(test::keyEvent('z', kCtrl | kShift));  // Ctrl+Shift+Z redoes too
  EXPECT_NEAR(editor.poses()[0].translation_mm[0], 5, 1e-4);
}

TEST_F(BoneInteractionTest, ALockedBoneCannotBePickedOrMovedUntilUnlocked) {
  click({-15, -10, 0});
  EXPECT_TRUE(send(test::keyEvent('l')));
  EXPECT_TRUE(editor.locked(0));
  EXPECT_EQ(editor.selected(), std::nullopt);
  EXPECT_NE(hud.statusText().find("locked: left"), std::string::npos) << hud.statusText();
  click({-15, -10, 0});
  EXPECT_EQ(editor.selected(), std::nullopt);
  EXPECT_NE(hud.statusText().find("left is locked"), std::string::npos) << hud.statusText();
  click({15, -10, 0});  // with another bone selected, a Ctrl+drag starting on the locked one moves nothing
  const Vec3 a = ndc({-13, -10, -3}), b = ndc({-8, -10, 0});
  EXPECT_FALSE(send(test::mouseEvent(GUIEventAdapter::PUSH, a[0], a[1], GUIEventAdapter::LEFT_MOUSE_BUTTON, kCtrl)));
  send(test::mouseEvent(GUIEventAdapter::DRAG, b[0], b[1], GUIEventAdapter::LEFT_MOUSE_BUTTON, kCtrl));
  send(test::mouseEvent(GUIEventAdapter::RELEASE, b[0], b[1], GUIEventAdapter::LEFT_MOUSE_BUTTON, kCtrl));
  EXPECT_EQ(editor.poses()[0].translation_mm, (Vec3{0, 0, 0}));
  EXPECT_EQ(editor.poses()[1].translation_mm, (Vec3{0, 0, 0}));
  send(test::keyEvent('R'));  // reset all leaves it too
  EXPECT_TRUE(send(test::keyEvent('L')));
  EXPECT_FALSE(editor.locked(0));
  click({-15, -10, 0});
  EXPECT_EQ(editor.selected(), std::optional<size_t>(0));
}

TEST_F(BoneInteractionTest, TwoClicksInMeasuringModeMeasureBetweenSurfacePointsThatFollowTheBones) {
  EXPECT_TRUE(send(test::keyEvent('m')));
  click({-13, -10, 2});  // the left cube's front face, 2 mm right of its middle
  click({13, -10, 2});   // the right one's, 2 mm left of its middle: 26 mm apart
  ASSERT_EQ(editor.measurements().size(), 1u);
  EXPECT_NEAR(editor.distance(editor.measurements()[0]), 26, 1e-3);
  EXPECT_EQ(editor.selected(), std::nullopt) << "measuring clicks select nothing";
  EXPECT_EQ(scene.measurementsShown(), 1u);
  EXPECT_NE(hud.statusText().find("left to right: 26.00 mm"), std::string::npos) << hud.statusText();
  // Move the right cube 4 mm left: the measurement follows it.
  editor.select(1);
  editor.moveSelected({kIdentity3, {-4, 0, 0}});
  EXPECT_NEAR(editor.distance(editor.measurements()[0]), 22, 1e-3);
  // Saved with the scene, and back after clearing.
  EXPECT_TRUE(editor.hasUnsavedMoves());
  EXPECT_TRUE(send(test::keyEvent('s', kCtrl)));
  auto file = formats::readSceneFile(dir / "cubes.scene.json");
  ASSERT_TRUE(file) << file.error().message;
  ASSERT_EQ(file->measurements.size(), 1u);
  EXPECT_EQ(file->measurements[0].from_bone, "left");
  EXPECT_NEAR(file->measurements[0].distance_mm, 22, 1e-3);
  EXPECT_TRUE(send(test::keyEvent('M')));
  EXPECT_EQ(scene.measurementsShown(), 0u);
  EXPECT_TRUE(send(test::keyEvent('l', kCtrl)));
  ASSERT_EQ(editor.measurements().size(), 1u);
  EXPECT_EQ(scene.measurementsShown(), 1u);
  EXPECT_NEAR(editor.distance(editor.measurements()[0]), 22, 1e-3);
}

// The tracked stylus measures too: in measuring mode its big button marks the
// point where its ray meets a bone, and grabs nothing.
TEST_F(BoneInteractionTest, InMeasuringModeTheStylusMarksPointsWhereItsRayMeetsTheBones) {
  StylusInteraction stylus{scene, editor};
  stylus.onBigPress([this](const osgkit::Pick& pick) { return interaction->takeStylusPress(pick); });
  // The stylus 200 mm in front (−y, the anterior camera's side) of (x, 2), pointing along +y.
  auto press = [&](double x) {
    device::DeviceState s;
    s.connected = true;
    s.stylus = Pose{axisAngleRotation({1, 0, 0}, M_PI / 2), {x, -200, 2}};
    for (double big : {0.0, 1.0, 0.0}) {
      s.big_button = big;
      stylus.update(s, osg::Matrixd::identity());
    }
  };
  press(-13);  // not measuring: the press grabs (and lets go)
  EXPECT_EQ(editor.selected(), std::optional<size_t>(0));
  EXPECT_TRUE(editor.measurements().empty());
  editor.select(std::nullopt);
  EXPECT_TRUE(send(test::keyEvent('m')));
  press(-13);
  EXPECT_EQ(stylus.grabbed(), std::nullopt);
  press(13);
  ASSERT_EQ(editor.measurements().size(), 1u);
  EXPECT_NEAR(editor.distance(editor.measurements()[0]), 26, 1e-3);
  EXPECT_EQ(editor.selected(), std::nullopt) << "measuring presses select nothing";
}

TEST_F(BoneInteractionTest, UShowsAndHidesTheRuler) {
  EXPECT_FALSE(scene.rulerVisible());
  EXPECT_TRUE(send(test::keyEvent('u')));
  EXPECT_TRUE(scene.rulerVisible());
  send(test::keyEvent('u'));
  EXPECT_FALSE(scene.rulerVisible());
}

TEST_F(BoneInteractionTest, OverlapIsHighlightedOnBothBonesExactlyWhileTheyOverlap) {
  click({15, -10, 0});
  drag({17, -10, -3}, {5, -10, -3}, kCtrl);  // 12 mm to the left: 2 mm into the left cube
  EXPECT_TRUE(pair().intersecting);
  EXPECT_GT(scene.highlightedTriangles(0), 0u);
  EXPECT_GT(scene.highlightedTriangles(1), 0u);
  send(test::keyEvent('z', kCtrl));
  EXPECT_FALSE(pair().overlapping());
  EXPECT_EQ(scene.highlightedTriangles(0), 0u);
  EXPECT_EQ(scene.highlightedTriangles(1), 0u);
}

TEST_F(BoneInteractionTest, ShiftDragRotatesAboutTheBonesCentre) {
  click({-15, -10, 0});
  const Vec3 before = editor.poses()[0].apply({-15, 0, 0});
  drag({-13, -10, -3}, {-3, -10, -3}, kShift);
  const Pose& p = editor.poses()[0];
  const Vec3 after = p.apply({-15, 0, 0});
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(after[i], before[i], 1e-6);
  EXPECT_LT(p.rotation[0][0], 0.999);      // it did turn
  EXPECT_NEAR(p.rotation[2][2], 1, 1e-9);  // about the screen's vertical (z)
}

TEST_F(BoneInteractionTest, KeysNudgeAndResetTheSelectedBone) {
  click({15, -10, 0});
  send(test::keyEvent(GUIEventAdapter::KEY_Right));
  send(test::keyEvent(GUIEventAdapter::KEY_Up, kShift));
  send(test::keyEvent(GUIEventAdapter::KEY_Page_Up));
  const Vec3 t = editor.poses()[1].translation_mm;
  EXPECT_NEAR(t[0], 1, 1e-12);
  EXPECT_NEAR(t[2], 0.1, 1e-12);
  EXPECT_NEAR(t[1], -1, 1e-12);  // towards the eye
  send(test::keyEvent('r'));
  EXPECT_EQ(editor.poses()[1].translation_mm, (Vec3{0, 0, 0}));
  send(test::keyEvent('z', kCtrl));  // a reset is undoable
  EXPECT_NEAR(editor.poses()[1].translation_mm[0], 1, 1e-12);
}

TEST_F(BoneInteractionTest, WithoutASelectionModifiedDragsOnBackgroundLeaveTheCameraAlone) {
  EXPECT_FALSE(send(test::mouseEvent(GUIEventAdapter::PUSH, 0, 0.9, GUIEventAdapter::LEFT_MOUSE_BUTTON, kCtrl)));
  EXPECT_FALSE(send(test::mouseEvent(GUIEventAdapter::DRAG, 0.2, 0.9, GUIEventAdapter::LEFT_MOUSE_BUTTON, kCtrl)));
  EXPECT_EQ(editor.history().undoCount(), 0u);
}

TEST_F(BoneInteractionTest, SaveAndLoadThePlacementsFileRoundTripAndABadFileChangesNothing) {
  click({15, -10, 0});
  send(test::keyEvent(GUIEventAdapter::KEY_Left));
  send(test::keyEvent(']'));
  const Pose saved = editor.poses()[1];
  EXPECT_TRUE(send(test::keyEvent('s', kCtrl)));
  auto written = formats::readPlacements(dir / "cubes.scene.json");
  ASSERT_TRUE(written) << written.error().message;
  ASSERT_EQ(written->size(), 2u);
  EXPECT_EQ((*written)[1].name, "right");

  send(test::keyEvent('R'));  // every bone back as segmented
  EXPECT_EQ(editor.poses()[1].translation_mm, (Vec3{0, 0, 0}));
  EXPECT_TRUE(send(test::keyEvent('l', kCtrl)));
  EXPECT_EQ(editor.poses()[1].translation_mm, saved.translation_mm);
  EXPECT_EQ(editor.poses()[1].rotation, saved.rotation);

  ASSERT_TRUE(formats::writePlacements({{"nosuchbone", {}}}, dir / "cubes.scene.json"));
  const Status refused = interaction->loadPlacements();
  ASSERT_FALSE(refused);
  EXPECT_NE(refused.error().message.find("'nosuchbone' is not in this scene"), std::string::npos);
  EXPECT_EQ(editor.poses()[1].translation_mm, saved.translation_mm);
}

TEST_F(BoneInteractionTest, WhatTheStatusLineSaysGoesOnceTheUserDoesSomethingElse) {
  send(test::keyEvent('z', kCtrl));
  EXPECT_NE(hud.statusText().find("nothing to undo"), std::string::npos) << hud.statusText();
  click({15, -10, 0});
  send(test::keyEvent(GUIEventAdapter::KEY_Left));
  send(test::keyEvent('z', kCtrl));  // a successful undo: no more "nothing to undo"
  EXPECT_EQ(hud.statusText().find("nothing to undo"), std::string::npos) << hud.statusText();
  send(test::keyEvent('s', kCtrl));
  EXPECT_NE(hud.statusText().find("saved "), std::string::npos) << hud.statusText();
  send(test::keyEvent('R'));
  EXPECT_EQ(hud.statusText().find("saved "), std::string::npos) << hud.statusText();
}

TEST_F(BoneInteractionTest, ResettingWithNothingSelectedSaysSo) {
  EXPECT_TRUE(send(test::keyEvent('r')));
  EXPECT_NE(hud.statusText().find("no bone selected: click one (R resets every bone)"), std::string::npos)
      << hud.statusText();
}

TEST_F(BoneInteractionTest, EscQuitsAtOnceWithNothingUnsavedAndAsksFirstWithUnsavedMoves) {
  int quits = 0;
  interaction->onQuit([&quits] { ++quits; });
  send(test::keyEvent(GUIEventAdapter::KEY_Escape));
  EXPECT_EQ(quits, 1);
  EXPECT_FALSE(interaction->quitWithoutSaving());

  click({15, -10, 0});
  send(test::keyEvent(GUIEventAdapter::KEY_Left));
  send(test::keyEvent(GUIEventAdapter::KEY_Escape));
  EXPECT_EQ(quits, 1);  // asked, not quit
  EXPECT_NE(hud.statusText().find("unsaved moves: Ctrl+S saves them to " + (dir / "cubes.scene.json").string() +
                                  "; Esc again quits without saving"),
            std::string::npos)
      << hud.statusText();
  send(test::keyEvent(GUIEventAdapter::KEY_Left));  // another key: the question is off
  send(test::keyEvent(GUIEventAdapter::KEY_Escape));
  EXPECT_EQ(quits, 1);
  send(test::keyEvent(GUIEventAdapter::KEY_Escape));
  EXPECT_EQ(quits, 2);
  EXPECT_TRUE(interaction->quitWithoutSaving());

  send(test::keyEvent('s', kCtrl));  // saved: Esc quits at once again
  send(test::keyEvent(GUIEventAdapter::KEY_Escape));
  EXPECT_EQ(quits, 3);
  EXPECT_FALSE(interaction->quitWithoutSaving());
}

}  // namespace
}  // namespace osteon::viewer

namespace osteon::viewer {
namespace {

// With several screens, osgViewer lists the camera under the mouse in the event's
// pointer data; picking and dragging go through that camera.
class SecondScreenTest : public BoneInteractionTest {
 protected:
  void SetUp() override {
    // Looking from the patient's left (+x) at the origin, head up: screen right is +y.
    side->setViewMatrixAsLookAt({200, 0, 0}, {0, 0, 0}, {0, 0, 1});
    side->setProjectionMatrixAsPerspective(30, 1, 1, 1000);
    side->setViewport(400, 0, 400, 400);
  }
  osg::ref_ptr<GUIEventAdapter> onSide(GUIEventAdapter::EventType type, const Vec3& world, int modifiers = 0) {
    const Vec3 p = projectToNdc(world, test::frameOf(*side));
    osg::ref_ptr<GUIEventAdapter> e = test::mouseEvent(type, p[0], p[1], GUIEventAdapter::LEFT_MOUSE_BUTTON, modifiers);
    // As osgViewer lists them: the window, the camera under the mouse, then the
    // master camera with the mouse carried into its coordinates (here off its screen).
    e->addPointerData(new osgGA::PointerData(nullptr, 500, 0, 800, 200, 0, 400));
    e->addPointerData(
        new osgGA::PointerData(side.get(), static_cast<float>(p[0]), -1, 1, static_cast<float>(p[1]), -1, 1));
    e->addPointerData(new osgGA::PointerData(camera.get(), -6, -1, 1, 0.2f, -1, 1));
    return e;
  }
  osg::ref_ptr<osg::Camera> side = new osg::Camera;
};

TEST_F(SecondScreenTest, AClickPicksThroughTheCameraOfTheScreenUnderTheMouse) {
  // From the side, straight at the origin, the right cube (x 5 … 25) is in front;
  // from the front that ray would pass between the cubes.
  send(onSide(GUIEventAdapter::PUSH, {25, 0, 0}));
  send(onSide(GUIEventAdapter::RELEASE, {25, 0, 0}));
  EXPECT_EQ(editor.selected(), std::optional<size_t>(1));
}

TEST_F(SecondScreenTest, ACtrlDragMovesTheBoneInThatScreensPlane) {
  // Grab the right cube's outer face (x = 25) and drag 6 mm to the screen's right (+y).
  EXPECT_TRUE(send(onSide(GUIEventAdapter::PUSH, {25, -2, 3}, kCtrl)));
  for (double y : {0.0, 2.0, 4.0}) send(onSide(GUIEventAdapter::DRAG, {25, y, 3}, kCtrl));
  EXPECT_TRUE(send(onSide(GUIEventAdapter::RELEASE, {25, 4, 3}, kCtrl)));
  EXPECT_EQ(editor.selected(), std::optional<size_t>(1));
  const Vec3 t = editor.poses()[1].translation_mm;
  EXPECT_NEAR(t[0], 0, 1e-4);
  EXPECT_NEAR(t[1], 6, 1e-4);
  EXPECT_NEAR(t[2], 0, 1e-4);
}

}  // namespace
}  // namespace osteon::viewer
