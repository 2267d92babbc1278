// The studio window's mouse, keys and worker without a window: a small knee
// phantom, synthetic events in window pixels, the session's seeds and labels
// checked after each.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <map>
#include <optional>
#include <set>
#include <thread>

#include <gtest/gtest.h>
#include <osgGA/GUIActionAdapter>
#include <osgGA/GUIEventAdapter>

#include "ImGuiLayer.h"
#include "StudioController.h"
#include "StudioInput.h"
#include "StudioScene.h"
#include "StudioScreen.h"
#include "common/Text.h"
#include "osgkit/SliceImages.h"
#include "support/SmallKnee.h"
#include "support/TempDir.h"

namespace osteon::studio_app {
namespace {

using osgGA::GUIEventAdapter;
using Kind = formats::StudioActionKind;
constexpr int kWidth = 1000, kHeight = 800;
constexpr int kCtrl = GUIEventAdapter::MODKEY_LEFT_CTRL;
constexpr int kShift = GUIEventAdapter::MODKEY_LEFT_SHIFT;

// A small phantom: the same knee at a quarter of the voxels along x and y.
const phantom::KneePhantom& smallKnee() { return test::smallKnee({192, 192, 64}); }

struct NoAction : osgGA::GUIActionAdapter {
  void requestRedraw() override {}
  void requestContinuousUpdate(bool) override {}
  void requestWarpPointer(float, float) override {}
};

// The events' clock: a second between events unless a test says otherwise, so two
// clicks are never taken for a double click by accident.
double event_time_s = 0;

// An event at window pixel (x from the left, y from the bottom), a second after the last.
osg::ref_ptr<GUIEventAdapter> mouse(GUIEventAdapter::EventType type, double x, double y,
                                    int button = GUIEventAdapter::LEFT_MOUSE_BUTTON, int modifiers = 0) {
  osg::ref_ptr<GUIEventAdapter> e = new GUIEventAdapter;
  e->setTime(event_time_s += 1.0);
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
  // A left drag on the axial view from one point to another (on one row), in four moves.
  void dragAlongX(const Vec3& from_lps, const Vec3& to_lps) {
    const auto from = axialPixelOf(from_lps), to = axialPixelOf(to_lps);
    send(mouse(GUIEventAdapter::PUSH, from.first, from.second));
    for (double s : {0.25, 0.5, 0.75, 1.0})
      send(mouse(GUIEventAdapter::DRAG, from.first + s * (to.first - from.first), from.second));
    send(mouse(GUIEventAdapter::RELEASE, to.first, to.second));
  }
  // The candidates connected to the seed (its chain), which a double click accepts.
  std::vector<size_t> connectedGroupOf(size_t id) {
    const auto group = session->seeds().connectedGroup(id);
    EXPECT_GT(group.size(), 3u) << "the candidate connects to few others";
    return group;
  }
  std::vector<size_t> acceptedSeeds() const {
    std::vector<size_t> accepted;
    for (size_t n : session->seeds().ids())
      if (session->seeds().seed(n)->state == SeedState::Accepted) accepted.push_back(n);
    return accepted;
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
  dragAlongX(c + Vec3{-10, 0, 0}, c + Vec3{10, 0, 0});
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

// The threshold brush on (the panel's checkbox and range): the same drag paints only
// the voxels whose HU lie in the range, and the step says so.
TEST_F(StudioInputTest, WithTheThresholdBrushOnADragPaintsOnlyTheVoxelsInItsHuRange) {
  controller->setCurrentBone("femur");
  ASSERT_TRUE(send(key('p')));
  controller->brush().masks["hu_range"] = {true, {700, 3071}};
  const Vec3 c = view->crosshair();
  dragAlongX(c + Vec3{-40, 0, 0}, c + Vec3{40, 0, 0});
  const LabelInfo* femur = session->labels().table.findByName("femur");
  ASSERT_NE(femur, nullptr) << controller->status();
  const auto& voxels = session->labels().image.voxels;
  const auto& hu = session->ct().smoothed.voxels;
  int64_t painted = 0, below = 0;
  for (size_t v = 0; v < voxels.size(); ++v)
    if (voxels[v] == femur->value) ++painted, below += hu[v] < 700;
  EXPECT_GT(painted, 0) << "the stroke crossed no cortex: move it";
  EXPECT_EQ(below, 0);
  EXPECT_EQ(session->historyNames().back(), "paint femur within 700 … 3071 HU, " + withThousands(painted) + " voxels");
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
  // The labels are not saved: Esc asks first, another key forgets the question, a
  // second Esc in a row quits; after Ctrl+S one Esc quits.
  EXPECT_TRUE(send(key(GUIEventAdapter::KEY_Escape)));
  EXPECT_FALSE(input->quitRequested());
  EXPECT_EQ(controller->status(), "the labels have changes not saved: Ctrl+S saves them; Esc again quits without them");
  EXPECT_TRUE(send(key('b')));  // the bone window: not a quit
  EXPECT_TRUE(send(key(GUIEventAdapter::KEY_Escape)));
  EXPECT_FALSE(input->quitRequested());
  EXPECT_TRUE(send(key(GUIEventAdapter::KEY_Escape)));
  EXPECT_TRUE(input->quitRequested());
}

TEST_F(StudioInputTest, AfterCtrlSOneEscQuits) {
  findSeedsAndShowACandidate();
  controller->request(formats::makeAction(Kind::AcceptNear, view->crosshair(), 200, "bone-1"));
  controller->request(formats::makeAction(Kind::Segment));
  waitForWorker();
  ASSERT_FALSE(session->labels().table.labels.empty()) << controller->status();
  EXPECT_TRUE(controller->labelsUnsaved());
  EXPECT_TRUE(send(key('s', kCtrl)));
  EXPECT_TRUE(std::filesystem::exists(dir / "knee.seg.nrrd")) << controller->status();
  EXPECT_FALSE(controller->labelsUnsaved());
  EXPECT_TRUE(send(key(GUIEventAdapter::KEY_Escape)));
  EXPECT_TRUE(input->quitRequested());
}

std::string seedsText(size_t n) { return std::to_string(n) + (n == 1 ? " seed" : " seeds"); }

// The ids of the seeds in state `state` whose positions lie in the axial
// slice through `z` and within [lo, hi] in x and y.
std::vector<size_t> seedsInRect(const segmentation::SeedSession& seeds, const Vec3& lo, const Vec3& hi, double z,
                                double half_slice, std::optional<SeedState> state) {
  return seeds.inBox({lo[0], lo[1], z - half_slice}, {hi[0], hi[1], z + half_slice}, state);
}

TEST_F(StudioInputTest, ABoxDragAcceptsItsCandidatesAltDragRegroupsThemCtrlDragDiscardsThemADragFromASeedMovesIt) {
  const auto seed = findSeedsAndShowACandidate();
  controller->setCurrentBone("femur");
  const Vec3 c = seed.seed.lps_mm;
  const double half_slice = geometry().spacing_mm[2] / 2, pixel = geometry().spacing_mm[0];
  const Vec3 lo = c + Vec3{-40, -40, 0}, hi = c + Vec3{40, 40, 0};
  auto drag = [&](const Vec3& from, const Vec3& to, int modifiers) {
    const auto a = axialPixelOf(from), b = axialPixelOf(to);
    send(mouse(GUIEventAdapter::PUSH, a.first, a.second, GUIEventAdapter::LEFT_MOUSE_BUTTON, modifiers));
    send(mouse(GUIEventAdapter::DRAG, (a.first + b.first) / 2, (a.second + b.second) / 2,
               GUIEventAdapter::LEFT_MOUSE_BUTTON, modifiers));
    EXPECT_TRUE(scene->guideShown(StudioPane::Axial)) << "no guide while dragging";
    send(mouse(GUIEventAdapter::DRAG, b.first, b.second, GUIEventAdapter::LEFT_MOUSE_BUTTON, modifiers));
    send(mouse(GUIEventAdapter::RELEASE, b.first, b.second, GUIEventAdapter::LEFT_MOUSE_BUTTON, modifiers));
    EXPECT_FALSE(scene->guideShown(StudioPane::Axial));
    redraw();
  };
  // The candidates surely inside the box dragged (a pixel in from its edges), and
  // every seed surely outside it (a pixel out, or another slice).
  const Vec3 margin{pixel, pixel, 0};
  const auto inside = seedsInRect(session->seeds(), lo + margin, hi - margin, c[2], half_slice, SeedState::Candidate);
  ASSERT_FALSE(inside.empty());
  const auto near_box = seedsInRect(session->seeds(), lo - margin, hi + margin, c[2], half_slice, std::nullopt);
  const size_t seeds_before = session->seeds().ids().size();

  drag(lo, hi, 0);
  for (size_t id : inside) {
    EXPECT_EQ(session->seeds().seed(id)->state, SeedState::Accepted) << controller->status();
    EXPECT_EQ(session->seeds().seed(id)->bone, "femur");
  }
  size_t accepted = 0;
  for (size_t id : session->seeds().ids())
    if (session->seeds().seed(id)->state == SeedState::Accepted) {
      ++accepted;
      EXPECT_TRUE(std::count(near_box.begin(), near_box.end(), id)) << "seed " << id << " outside the box accepted";
    }
  EXPECT_GE(accepted, inside.size());
  EXPECT_EQ(session->historyNames().back(), "accept " + seedsText(accepted) + " into femur");

  // Alt: the box's accepted seeds (and candidates) go to the current bone: grouped into one.
  controller->setCurrentBone("tibia");
  drag(lo, hi, GUIEventAdapter::MODKEY_LEFT_ALT);
  for (size_t id : inside) EXPECT_EQ(session->seeds().seed(id)->bone, "tibia") << controller->status();
  EXPECT_EQ(session->historyNames().back(), "accept " + seedsText(accepted) + " into tibia");
  controller->setCurrentBone("femur");

  drag(lo, hi, kCtrl);  // Ctrl: the box's seeds discarded
  for (size_t id : inside) EXPECT_EQ(session->seeds().seed(id)->state, SeedState::Discarded);
  EXPECT_EQ(session->seeds().ids().size(), seeds_before);

  // From the seed itself: the seed goes where the drag ends, in the same slice.
  const Vec3 target = c + Vec3{6, -4, 0};
  drag(c, target, 0);
  EXPECT_TRUE(session->seeds().near(c, 1e-3).empty()) << controller->status();
  const auto moved = session->seeds().near(target, pixel);
  ASSERT_EQ(moved.size(), 1u);
  EXPECT_EQ(session->seeds().seed(moved[0])->seed.slice, seed.seed.slice);
  EXPECT_EQ(session->historyNames().back(), "move a seed");
  EXPECT_EQ(session->seeds().ids().size(), seeds_before);
  EXPECT_TRUE(send(key('z', kCtrl)));
  EXPECT_EQ(session->seeds().near(c, 1e-3).size(), 1u);
}

// As OSG's X11 window sends a double click: two presses 0.1 s apart where the first
// click was, no DOUBLECLICK event. Two clicks a second apart stay two clicks.
TEST_F(StudioInputTest, TwoPressesInQuickSuccessionAreADoubleClickTwoSlowOnesTwoClicks) {
  const auto seed = findSeedsAndShowACandidate();
  controller->setCurrentBone("femur");
  const size_t id = session->seeds().near(seed.seed.lps_mm, 1e-3).at(0);
  const auto group = connectedGroupOf(id);
  const auto [x, y] = axialPixelOf(seed.seed.lps_mm);
  click({x, y});
  click({x, y});  // a second later: the seed discarded again
  EXPECT_EQ(stateAt(seed.seed.lps_mm), SeedState::Discarded);
  EXPECT_TRUE(send(key('z', kCtrl)));
  EXPECT_TRUE(send(key('z', kCtrl)));
  EXPECT_EQ(stateAt(seed.seed.lps_mm), SeedState::Candidate);
  for (const auto& [type, dt] : {std::pair{GUIEventAdapter::PUSH, 1.0},
                                 {GUIEventAdapter::RELEASE, 0.05},
                                 {GUIEventAdapter::PUSH, 0.05},
                                 {GUIEventAdapter::RELEASE, 0.05}}) {
    auto e = mouse(type, x, y);
    e->setTime(event_time_s += dt - 1.0);  // the helper's second, taken back
    send(e);
  }
  redraw();
  EXPECT_EQ(acceptedSeeds(), group) << controller->status();
}

TEST_F(StudioInputTest, ADoubleClickAcceptsTheConnectedGroupDeleteDeletesTheSeedAAcceptsTheSlice) {
  const auto seed = findSeedsAndShowACandidate();
  controller->setCurrentBone("femur");
  const size_t id = session->seeds().near(seed.seed.lps_mm, 1e-3).at(0);
  const auto group = connectedGroupOf(id);
  const auto [x, y] = axialPixelOf(seed.seed.lps_mm);
  // As OSG sends one: press, release, the second press as a double click, release.
  send(mouse(GUIEventAdapter::PUSH, x, y));
  send(mouse(GUIEventAdapter::RELEASE, x, y));
  send(mouse(GUIEventAdapter::DOUBLECLICK, x, y));
  send(mouse(GUIEventAdapter::RELEASE, x, y));
  redraw();
  EXPECT_EQ(acceptedSeeds(), group) << controller->status();
  std::set<int64_t> slices;
  for (size_t n : group) slices.insert(session->seeds().seed(n)->seed.slice);
  EXPECT_GT(slices.size(), 3u) << "the group does not go on through the slices";

  // Delete over the seed deletes it.
  send(mouse(GUIEventAdapter::MOVE, x, y));
  EXPECT_TRUE(send(key(GUIEventAdapter::KEY_Delete)));
  EXPECT_FALSE(session->seeds().seed(id)) << controller->status();
  EXPECT_EQ(session->historyNames().back(), "delete 1 seed");

  // A: every candidate of the slice under the mouse accepted; the slice with the most.
  std::map<int64_t, size_t> per_slice;
  for (size_t n : session->seeds().ids())
    if (session->seeds().seed(n)->state == SeedState::Candidate) ++per_slice[session->seeds().seed(n)->seed.slice];
  ASSERT_FALSE(per_slice.empty());
  const auto [k, left] = *std::max_element(per_slice.begin(), per_slice.end(),
                                           [](const auto& a, const auto& b) { return a.second < b.second; });
  const Vec3 in_k = session->seeds().seed(session->seeds().inSlice(k, SeedState::Candidate).at(0))->seed.lps_mm;
  view->setCrosshair(in_k);
  controller->viewChanged();
  redraw();
  const auto over_k = axialPixelOf(in_k);
  send(mouse(GUIEventAdapter::MOVE, over_k.first, over_k.second));
  EXPECT_TRUE(send(key('a')));
  EXPECT_TRUE(session->seeds().inSlice(k, SeedState::Candidate).empty()) << controller->status();
  EXPECT_EQ(session->historyNames().back(), "accept " + seedsText(left) + " into femur");
  EXPECT_TRUE(send(key('d')));  // D: the slice's seeds, all discarded
  ASSERT_FALSE(session->seeds().inSlice(k).empty());
  for (size_t n : session->seeds().inSlice(k)) EXPECT_EQ(session->seeds().seed(n)->state, SeedState::Discarded);
}

TEST_F(StudioInputTest, ThePieceToolGivesTheClickedPieceAwayTheCutToolSplitsABoneAlongTheLine) {
  const Vec3 c = view->crosshair();
  auto count = [&](const std::string& bone) {
    const LabelInfo* label = session->labels().table.findByName(bone);
    const auto& voxels = session->labels().image.voxels;
    return label ? std::count(voxels.begin(), voxels.end(), label->value) : int64_t{0};
  };
  // A bar 40 mm long in the crosshair's axial slice, of bone "bar".
  formats::StudioAction bar = formats::makeAction(Kind::AddBone);
  bar.bone = "bar";
  ASSERT_TRUE(session->perform(bar));
  formats::StudioAction stroke = formats::makeAction(Kind::Paint, c + Vec3{-20, 0, 0}, 3, "bar");
  stroke.disc = true;
  stroke.path_lps_mm = {c + Vec3{20, 0, 0}};
  ASSERT_TRUE(session->perform(stroke));
  controller->viewChanged();
  redraw();
  const int64_t bar_voxels = count("bar");
  ASSERT_GT(bar_voxels, 100);

  // Cut across its middle: two bones, every voxel still one of them.
  ASSERT_TRUE(send(key('c')));
  EXPECT_EQ(controller->tool(), StudioTool::Cut);
  const auto from = axialPixelOf(c + Vec3{0, -8, 0}), to = axialPixelOf(c + Vec3{0, 8, 0});
  send(mouse(GUIEventAdapter::PUSH, from.first, from.second));
  send(mouse(GUIEventAdapter::DRAG, to.first, to.second));
  EXPECT_TRUE(scene->guideShown(StudioPane::Axial));
  send(mouse(GUIEventAdapter::RELEASE, to.first, to.second));
  redraw();
  const int64_t part = count("bar part 2");
  EXPECT_GT(part, bar_voxels / 4) << controller->status();
  EXPECT_EQ(count("bar") + part, bar_voxels);

  // The piece tool: a click on the new part gives it to the current bone.
  controller->setCurrentBone("rod");
  ASSERT_TRUE(send(key('i')));
  EXPECT_EQ(controller->tool(), StudioTool::Piece);
  const LabelInfo* part_label = session->labels().table.findByName("bar part 2");
  ASSERT_NE(part_label, nullptr);
  std::optional<Vec3> in_part;
  for (double x : {-15.0, 15.0}) {
    const Index3 v = nearestVoxel(geometry(), c + Vec3{x, 0, 0});
    if (session->labels().image.at(v[0], v[1], v[2]) == part_label->value) in_part = c + Vec3{x, 0, 0};
  }
  ASSERT_TRUE(in_part);
  click(axialPixelOf(*in_part));
  EXPECT_EQ(count("rod"), part) << controller->status();
  EXPECT_EQ(count("bar part 2"), 0);
  EXPECT_TRUE(send(key('z', kCtrl)));
  EXPECT_EQ(count("bar part 2"), part);

  // M: the models built for the handling view; the window closes for it.
  EXPECT_FALSE(input->quitRequested());
  EXPECT_TRUE(send(key('m')));
  EXPECT_TRUE(input->buildModelsRequested());
  EXPECT_TRUE(input->quitRequested());
}

TEST_F(StudioInputTest, LShowsTheViewUnderTheMouseAloneAndAgainAllFour) {
  const auto [x, y] = scene->windowPixelOf(StudioPane::Coronal, 0.5, 0.5);
  send(mouse(GUIEventAdapter::MOVE, x, y));
  EXPECT_TRUE(send(key('l')));
  ASSERT_EQ(scene->bigPane(), StudioPane::Coronal);
  const PixelRect& r = scene->paneRect(StudioPane::Coronal);
  EXPECT_EQ(r.width, kWidth);
  EXPECT_EQ(r.height, kHeight);
  for (double fx : {0.1, 0.5, 0.9})
    for (double fy : {0.1, 0.5, 0.9}) {
      const auto hit = scene->hit(fx * kWidth, fy * kHeight);
      ASSERT_TRUE(hit);
      EXPECT_EQ(hit->pane, StudioPane::Coronal);
    }
  // Its image still maps both ways, now across the whole area.
  const auto [cx, cy] = scene->windowPixelOf(StudioPane::Coronal, 0.3, 0.6);
  const auto back = scene->hit(cx, cy);
  ASSERT_TRUE(back && back->on_image);
  EXPECT_NEAR(back->u, 0.3, 2e-3);
  EXPECT_NEAR(back->v, 0.6, 2e-3);
  EXPECT_TRUE(send(key('l')));
  EXPECT_FALSE(scene->bigPane());
  EXPECT_EQ(scene->hit(kWidth * 0.25, kHeight * 0.75)->pane, StudioPane::Axial);
  EXPECT_EQ(scene->paneRect(StudioPane::Coronal).width, kWidth / 2);
}

TEST_F(StudioInputTest, OHidesTheSlicePlanesInThe3dViewAndShowsThemAgain) {
  ASSERT_TRUE(scene->planesVisible());
  EXPECT_TRUE(send(key('o')));
  EXPECT_FALSE(scene->planesVisible());
  EXPECT_EQ(controller->status(), "the slice planes hidden in the 3D view (O shows them)");
  EXPECT_TRUE(send(key('o')));
  EXPECT_TRUE(scene->planesVisible());
}

TEST_F(StudioInputTest, MWithoutBonesSaysToSegmentFirstAndStays) {
  EXPECT_TRUE(send(key('m')));
  EXPECT_FALSE(input->buildModelsRequested());
  EXPECT_FALSE(input->quitRequested());
  EXPECT_EQ(controller->status(), "build models: no bones yet: segment first (G)");
}

// "Render" in its name: the sanitized suite runs it with the window tests
// (scripts/test-sanitized.sh), without leak detection.
TEST_F(StudioInputTest, TheBoxDraggedRendersAsAYellowFrameOverTheAxialView) {
  if (!std::getenv("DISPLAY")) {
    if (std::getenv("CI")) FAIL() << "no X display for the render test, and CI is set";
    GTEST_SKIP() << "no X display (run under xvfb-run)";
  }
  const Vec3 c = view->crosshair();
  const auto a = axialPixelOf(c + Vec3{-30, -20, 0}), b = axialPixelOf(c + Vec3{30, 20, 0});
  send(mouse(GUIEventAdapter::PUSH, a.first, a.second));
  send(mouse(GUIEventAdapter::DRAG, b.first, b.second));
  ASSERT_TRUE(scene->guideShown(StudioPane::Axial));
  auto image = renderStudioScene(*scene, kWidth, kHeight);
  ASSERT_TRUE(image) << image.error().message;
  auto yellow = [&](double x, double y) {  // any of the 3×3 pixels about (x, y)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const unsigned char* p = (*image)->data(static_cast<int>(x) + dx, static_cast<int>(y) + dy);
        if (p[0] > 200 && p[1] > 180 && p[2] < 120) return true;
      }
    return false;
  };
  const double mid_x = (a.first + b.first) / 2, mid_y = (a.second + b.second) / 2;
  EXPECT_TRUE(yellow(mid_x, a.second)) << "the box's bottom edge";
  EXPECT_TRUE(yellow(mid_x, b.second)) << "the box's top edge";
  EXPECT_TRUE(yellow(a.first, mid_y)) << "the box's left edge";
  EXPECT_TRUE(yellow(b.first, mid_y)) << "the box's right edge";
  EXPECT_FALSE(yellow(mid_x, mid_y)) << "the box is a frame";
  send(mouse(GUIEventAdapter::RELEASE, b.first, b.second));
  EXPECT_FALSE(scene->guideShown(StudioPane::Axial));
}

}  // namespace
}  // namespace osteon::studio_app
