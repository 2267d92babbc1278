// The studio window's mouse, keys and worker without a window: a small knee
// phantom, synthetic events in window pixels, the session's seeds and labels
// checked after each.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <thread>

#include <gtest/gtest.h>
#include <osgGA/GUIActionAdapter>
#include <osgGA/GUIEventAdapter>

#include "ImGuiLayer.h"
#include "StudioController.h"
#include "StudioInput.h"
#include "StudioScene.h"
#include "common/Text.h"
#include "osgkit/SliceImages.h"
#include "phantom/KneePhantom.h"
#include "support/TempDir.h"

namespace osteon::studio_app {
namespace {

using osgGA::GUIEventAdapter;
using Kind = formats::StudioActionKind;
constexpr int kWidth = 1000, kHeight = 800;
constexpr int kCtrl = GUIEventAdapter::MODKEY_LEFT_CTRL;
constexpr int kShift = GUIEventAdapter::MODKEY_LEFT_SHIFT;

// A small phantom: the same knee at a quarter of the voxels along x and y.
const phantom::KneePhantom& smallKnee() {
  static const phantom::KneePhantom knee = [] {
    phantom::PhantomParams params;
    params.size = {192, 192, 64};
    return std::move(*phantom::makeKneePhantom(params));
  }();
  return knee;
}

struct NoAction : osgGA::GUIActionAdapter {
  void requestRedraw() override {}
  void requestContinuousUpdate(bool) override {}
  void requestWarpPointer(float, float) override {}
};

// An event at window pixel (x from the left, y from the bottom).
osg::ref_ptr<GUIEventAdapter> mouse(GUIEventAdapter::EventType type, double x, double y,
                                    int button = GUIEventAdapter::LEFT_MOUSE_BUTTON, int modifiers = 0) {
  osg::ref_ptr<GUIEventAdapter> e = new GUIEventAdapter;
  e->setEventType(type);
  e->setWindowRectangle(0, 0, kWidth, kHeight);
  e->setInputRange(0, 0, kWidth, kHeight);
  e->setMouseYOrientation(GUIEventAdapter::Y_INCREASING_UPWARDS);
  e->setX(static_cast<float>(x));
  e->setY(static_cast<float>(y));
  e->setButton(button);
  e->setModKeyMask(static_cast<unsigned>(modifiers));
  return e;
}

osg::ref_ptr<GUIEventAdapter> key(int k, int modifiers = 0) {
  osg::ref_ptr<GUIEventAdapter> e = new GUIEventAdapter;
  e->setEventType(GUIEventAdapter::KEYDOWN);
  e->setKey(k);
  e->setUnmodifiedKey(k);
  e->setModKeyMask(static_cast<unsigned>(modifiers));
  return e;
}

class StudioInputTest : public ::testing::Test {
 protected:
  void SetUp() override {
    auto opened = studio::StudioSession::open(smallKnee().ct, segmentation::SegmentationParams{});
    ASSERT_TRUE(opened) << opened.error().message;
    session = std::move(*opened);
    view = std::make_unique<StudioView>(geometry());
    controller = std::make_unique<StudioController>(
        *session, *view, StudioFiles{dir / "knee.seg.nrrd", dir / "knee.mrk.json", dir / "knee.session.json"});
    scene = std::make_unique<StudioScene>(geometry());
    scene->layout({0, 0, kWidth, kHeight});
    input = new StudioInput(*controller, *scene, *panels);
    redraw();
  }
  const VolumeGeometry& geometry() const { return smallKnee().ct.geometry; }
  bool send(const osg::ref_ptr<GUIEventAdapter>& e) { return input->handle(*e, action); }
  void redraw() {
    controller->poll();
    if (controller->takeSlicesChanged()) scene->showSlices(*view, *session);
  }
  void waitForWorker() {
    const auto start = std::chrono::steady_clock::now();
    while (controller->busy() && std::chrono::steady_clock::now() - start < std::chrono::seconds(120)) {
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
      controller->poll();
    }
    ASSERT_FALSE(controller->busy());
    redraw();
  }
  // The window pixel of a point on the axial view (the crosshair's slice).
  std::pair<double, double> axialPixelOf(const Vec3& lps) {
    const auto [w, h] = osgkit::sliceSize(geometry(), osgkit::SliceAxis::Axial);
    const auto [column, row] =
        osgkit::pixelOfVoxel(geometry(), osgkit::SliceAxis::Axial, nearestVoxel(geometry(), lps));
    return scene->windowPixelOf(StudioPane::Axial, (column + 0.5) / static_cast<double>(w),
                                (row + 0.5) / static_cast<double>(h));
  }
  void click(std::pair<double, double> at, int modifiers = 0) {
    send(mouse(GUIEventAdapter::PUSH, at.first, at.second, GUIEventAdapter::LEFT_MOUSE_BUTTON, modifiers));
    send(mouse(GUIEventAdapter::RELEASE, at.first, at.second, GUIEventAdapter::LEFT_MOUSE_BUTTON, modifiers));
    redraw();
  }
  // The first candidate of the automatic search, with the crosshair on it.
  segmentation::SessionSeed findSeedsAndShowACandidate() {
    controller->request(formats::makeAction(Kind::FindSeeds));
    EXPECT_TRUE(controller->busy());
    waitForWorker();
    for (size_t id : session->seeds().ids()) {
      const auto seed = *session->seeds().seed(id);
      if (seed.state != SeedState::Candidate) continue;
      view->setCrosshair(seed.seed.lps_mm);
      controller->viewChanged();
      redraw();
      return seed;
    }
    ADD_FAILURE() << "the search found no candidate";
    return {};
  }
  SeedState stateAt(const Vec3& lps) {
    const auto ids = session->seeds().near(lps, 1e-3);
    EXPECT_EQ(ids.size(), 1u);
    return ids.empty() ? SeedState::Candidate : session->seeds().seed(ids[0])->state;
  }

  test::TempDir dir;
  std::unique_ptr<studio::StudioSession> session;
  std::unique_ptr<StudioView> view;
  std::unique_ptr<StudioController> controller;
  std::unique_ptr<StudioScene> scene;
  osg::ref_ptr<ImGuiLayer> panels = new ImGuiLayer([] {});  // never drawn: takes no event
  osg::ref_ptr<StudioInput> input;
  NoAction action;
};

TEST_F(StudioInputTest, AClickValidatesTheSeedUnderItCtrlZUndoesAndCtrlSSavesSeedsAndSession) {
  const auto seed = findSeedsAndShowACandidate();
  controller->setCurrentBone("femur");
  click(axialPixelOf(seed.seed.lps_mm));
  EXPECT_EQ(stateAt(seed.seed.lps_mm), SeedState::Accepted) << controller->status();
  EXPECT_EQ(session->seeds().seed(session->seeds().near(seed.seed.lps_mm, 1e-3).at(0))->bone, "femur");
  click(axialPixelOf(seed.seed.lps_mm));  // again: discarded
  EXPECT_EQ(stateAt(seed.seed.lps_mm), SeedState::Discarded);

  EXPECT_TRUE(send(key('z', kCtrl)));
  EXPECT_EQ(stateAt(seed.seed.lps_mm), SeedState::Accepted);
  EXPECT_TRUE(send(key('y', kCtrl)));
  EXPECT_EQ(stateAt(seed.seed.lps_mm), SeedState::Discarded);
  EXPECT_TRUE(send(key('z', kCtrl)));

  EXPECT_FALSE(std::filesystem::exists(dir / "knee.mrk.json"));
  EXPECT_TRUE(send(key('s', kCtrl)));
  EXPECT_TRUE(std::filesystem::exists(dir / "knee.mrk.json")) << controller->status();
  EXPECT_TRUE(std::filesystem::exists(dir / "knee.session.json"));
  EXPECT_FALSE(std::filesystem::exists(dir / "knee.seg.nrrd"));  // no labels yet, nothing written
  const auto log = formats::readStudioSession(dir / "knee.session.json");
  ASSERT_TRUE(log) << log.error().message;
  ASSERT_EQ(log->log.size(), 6u);  // find, accept, discard, undo, redo, undo
  EXPECT_EQ(log->log[1].kind, Kind::AcceptNear);
  EXPECT_EQ(log->log[1].bone, "femur");
}

TEST_F(StudioInputTest, CtrlClickAddsASeedInTheCurrentBoneAndAPlainClickMovesTheCrosshair) {
  controller->setCurrentBone("tibia");
  const Vec3 centre = view->crosshair();
  const Vec3 target = centre + Vec3{10, -5, 0};
  click(axialPixelOf(target), kCtrl);
  const auto bones = session->seeds().acceptedBones();
  ASSERT_EQ(bones.size(), 1u) << controller->status();
  EXPECT_EQ(bones[0].name, "tibia");
  ASSERT_EQ(bones[0].points_lps_mm.size(), 1u);
  for (int a = 0; a < 2; ++a) EXPECT_NEAR(bones[0].points_lps_mm[0][a], target[a], geometry().spacing_mm[a]);

  const Vec3 elsewhere = centre + Vec3{-20, 15, 0};
  click(axialPixelOf(elsewhere));
  for (int a = 0; a < 2; ++a) EXPECT_NEAR(view->crosshair()[a], elsewhere[a], geometry().spacing_mm[a]);
  EXPECT_NEAR(view->crosshair()[2], centre[2], 1e-9);  // the axial slice stays
  EXPECT_EQ(session->seeds().acceptedBones()[0].points_lps_mm.size(), 1u);
}

TEST_F(StudioInputTest, TheWheelAndPageKeysStepTheSliceUnderTheMouseShiftDragSetsWindowAndLevel) {
  const Vec3 before = view->crosshair();
  const auto [x, y] = axialPixelOf(before);
  send(mouse(GUIEventAdapter::MOVE, x, y));
  osg::ref_ptr<GUIEventAdapter> wheel = mouse(GUIEventAdapter::SCROLL, x, y);
  wheel->setScrollingMotion(GUIEventAdapter::SCROLL_UP);
  EXPECT_TRUE(send(wheel));
  EXPECT_NEAR(view->crosshair()[2], before[2] + geometry().spacing_mm[2], 1e-6);
  EXPECT_NEAR(view->crosshair()[0], before[0], 1e-6);
  EXPECT_TRUE(send(key(GUIEventAdapter::KEY_Page_Down)));
  EXPECT_TRUE(send(key(GUIEventAdapter::KEY_Page_Down)));
  EXPECT_NEAR(view->crosshair()[2], before[2] - geometry().spacing_mm[2], 1e-6);
  EXPECT_NE(input->cursorText().find("HU "), std::string::npos) << input->cursorText();
  EXPECT_NE(input->cursorText().find("RAS ("), std::string::npos);

  const osgkit::WindowLevel start = view->window();
  send(mouse(GUIEventAdapter::PUSH, x, y, GUIEventAdapter::LEFT_MOUSE_BUTTON, kShift));
  send(mouse(GUIEventAdapter::DRAG, x + 50, y + 20, GUIEventAdapter::LEFT_MOUSE_BUTTON, kShift));
  send(mouse(GUIEventAdapter::RELEASE, x + 50, y + 20, GUIEventAdapter::LEFT_MOUSE_BUTTON, kShift));
  EXPECT_NEAR(view->window().window, start.window + 200, 1e-6);
  EXPECT_NEAR(view->window().level, start.level + 40, 1e-6);
  EXPECT_NEAR(view->crosshair()[2], before[2] - geometry().spacing_mm[2], 1e-6);  // a drag is not a click
}

TEST_F(StudioInputTest, APaintDragIsOneStrokeOfTheCurrentBoneThatCtrlZTakesBackWhole) {
  controller->setCurrentBone("femur");
  ASSERT_TRUE(send(key('p')));
  EXPECT_EQ(controller->tool(), StudioTool::Paint);
  const Vec3 c = view->crosshair();
  const auto from = axialPixelOf(c + Vec3{-10, 0, 0}), to = axialPixelOf(c + Vec3{10, 0, 0});
  send(mouse(GUIEventAdapter::PUSH, from.first, from.second));
  for (double s : {0.25, 0.5, 0.75, 1.0})
    send(mouse(GUIEventAdapter::DRAG, from.first + s * (to.first - from.first), from.second));
  send(mouse(GUIEventAdapter::RELEASE, to.first, to.second));
  redraw();
  const LabelInfo* femur = session->labels().table.findByName("femur");
  ASSERT_NE(femur, nullptr) << controller->status();
  const auto& voxels = session->labels().image.voxels;
  const int64_t painted = std::count(voxels.begin(), voxels.end(), femur->value);
  // A 3 mm disc swept 20 mm in one axial slice: about (pi r^2 + 2 r L) / pixel area.
  const double area_mm2 = M_PI * 9 + 2 * 3 * 20, pixel_mm2 = geometry().spacing_mm[0] * geometry().spacing_mm[1];
  EXPECT_NEAR(painted, area_mm2 / pixel_mm2, 0.15 * area_mm2 / pixel_mm2);
  ASSERT_EQ(session->historyNames().size(), 2u);  // the bone made, then the stroke
  EXPECT_EQ(session->historyNames().back(), "paint femur, " + withThousands(painted) + " voxels");

  EXPECT_TRUE(send(key('z', kCtrl)));
  EXPECT_EQ(std::count(voxels.begin(), voxels.end(), femur->value), 0);
  EXPECT_EQ(session->historyNames().size(), 1u);
}

TEST_F(StudioInputTest, ZoomKeepsThePointUnderTheCursorAndTheInverseMappingAgrees) {
  const auto [x, y] = scene->windowPixelOf(StudioPane::Axial, 0.3, 0.6);
  const auto before = scene->hit(x, y);
  ASSERT_TRUE(before && before->on_image);
  EXPECT_EQ(before->pane, StudioPane::Axial);
  EXPECT_NEAR(before->u, 0.3, 2e-3);
  EXPECT_NEAR(before->v, 0.6, 2e-3);
  const double step_before = scene->hit(x + 30, y)->u - before->u;
  scene->zoom(StudioPane::Axial, 3, before->u, before->v);
  const auto after = scene->hit(x, y);
  ASSERT_TRUE(after);
  EXPECT_NEAR(after->u, before->u, 2e-3);
  EXPECT_NEAR(after->v, before->v, 2e-3);
  EXPECT_NEAR(scene->hit(x + 30, y)->u - after->u, step_before / 3, 1e-3);  // 3× closer
  EXPECT_EQ(scene->hit(kWidth * 0.75, kHeight * 0.75)->pane, StudioPane::ThreeD);
  EXPECT_EQ(scene->hit(kWidth * 0.25, kHeight * 0.25)->pane, StudioPane::Sagittal);
  EXPECT_EQ(scene->hit(kWidth * 0.75, kHeight * 0.25)->pane, StudioPane::Coronal);
}

TEST_F(StudioInputTest, TheWorkerSegmentsWhileTheWindowIsFreeCancelLeavesTheLabelsAndABusySessionRefuses) {
  findSeedsAndShowACandidate();
  formats::StudioAction accept = formats::makeAction(Kind::AcceptNear, view->crosshair(), 200, "bone-1");
  controller->request(accept);
  ASSERT_FALSE(session->seeds().acceptedBones().empty()) << controller->status();

  controller->request(formats::makeAction(Kind::Segment));
  ASSERT_TRUE(controller->busy());
  controller->request(formats::makeAction(Kind::Undo));  // refused: the worker owns the session
  EXPECT_EQ(controller->status().rfind("busy: segment is running", 0), 0u) << controller->status();
  EXPECT_TRUE(send(key(GUIEventAdapter::KEY_Escape)));  // cancels, does not quit
  EXPECT_FALSE(input->quitRequested());
  waitForWorker();
  EXPECT_EQ(controller->status(), "segment: cancelled; nothing changed");
  EXPECT_TRUE(session->labels().table.labels.empty());
  EXPECT_EQ(session->log().back().kind, Kind::AcceptNear);

  controller->request(formats::makeAction(Kind::Segment));
  waitForWorker();
  EXPECT_FALSE(session->labels().table.labels.empty()) << controller->status();
  EXPECT_EQ(session->log().back().kind, Kind::Segment);
  EXPECT_TRUE(controller->takeLabelsChanged());
  EXPECT_TRUE(send(key(GUIEventAdapter::KEY_Escape)));
  EXPECT_TRUE(input->quitRequested());
}

}  // namespace
}  // namespace osteon::studio_app
