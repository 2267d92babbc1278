// The studio's Dear ImGui layer: clicks between two frames land on the widget under
// them (ImGui 1.86 reads the buttons once a frame), and the panels' font has the
// characters the program's texts use beyond Latin-1.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "ImGuiLayer.h"
#include "SegmentationNotices.h"
#include "StudioInput.h"
#include "StudioPanels.h"
#include "StudioScene.h"
#include "StudioUi.h"
#include "osgkit/SliceImages.h"
#include "support/OsgEvents.h"
#include "support/SmallKnee.h"
#include "support/TempDir.h"

namespace osteon::studio_app {
namespace {

constexpr int kWindowWidth = 1600, kWindowHeight = 1000;  // the studio window's default size

struct IgnoredActions : osgGA::GUIActionAdapter {
  void requestRedraw() override {}
  void requestContinuousUpdate(bool) override {}
  void requestWarpPointer(float, float) override {}
};

// An event in window pixels from the top left, as OSG's X11 window delivers it.
osg::ref_ptr<osgGA::GUIEventAdapter> at(osgGA::GUIEventAdapter::EventType type, const WidgetRect& r) {
  osg::ref_ptr<osgGA::GUIEventAdapter> e = test::mouseEvent(type, 0, 0);
  e->setWindowRectangle(0, 0, kWindowWidth, kWindowHeight, false);  // the input range stays [-1, 1]
  e->setX(static_cast<float>((r.x0 + r.x1) / 2 / kWindowWidth * 2 - 1));
  e->setY(static_cast<float>(1 - (r.y0 + r.y1) / 2 / kWindowHeight * 2));
  return e;
}

// The studio's panels, and events given as the viewer gives them: to the ImGui
// layer first, then to the studio's input. No frame is drawn between the events: a
// click on the name field, the name typed, a click on New bone (each press and its
// release between two frames, as a 20 ms click arrives), then at once a Ctrl+click
// on the axial slice. The bone is made and the Ctrl+click reaches the slice.
TEST(ImGuiInput, ClicksBetweenTwoFramesLandOnThePanelsAndTheNextPressElsewhereReachesTheSlice) {
  if (!std::filesystem::exists("/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf")) {
    if (std::getenv("CI"))
      FAIL() << "fonts-dejavu-core is missing (scripts/install-deps.sh installs it), and CI is set";
    GTEST_SKIP() << "DejaVu Sans is not installed";
  }
  const phantom::KneePhantom& knee = test::smallKnee({96, 96, 32});
  auto opened = studio::StudioSession::open(knee.ct, segmentation::SegmentationParams{});
  ASSERT_TRUE(opened) << opened.error().message;
  test::TempDir dir;
  StudioView view(knee.ct.geometry);
  StudioController controller(**opened, view, studioFilesBeside(dir / "knee.nrrd"));
  StudioScene scene(knee.ct.geometry);
  scene.layout({0, kStatusHeightPx, kWindowWidth - kPanelWidthPx, kWindowHeight - kStatusHeightPx});
  scene.showSlices(view, **opened);
  StudioUi ui(controller, scene);
  const osg::ref_ptr<ImGuiLayer>& imgui = ui.imgui;
  const osg::ref_ptr<StudioInput>& input = ui.input;
  const StudioPanels& built = *ui.panels;
  for (int frame = 0; frame < 3; ++frame) imgui->layOut(kWindowWidth, kWindowHeight);
  const auto field = built.drawnAt("##newbone"), new_bone = built.drawnAt("New bone");
  ASSERT_TRUE(field && new_bone);
  IgnoredActions action;
  auto send = [&](const osg::ref_ptr<osgGA::GUIEventAdapter>& e) {
    imgui->handle(*e, action);
    input->handle(*e, action);
  };
  auto click = [&](const WidgetRect& r, int modifiers = 0) {
    for (auto type : {osgGA::GUIEventAdapter::PUSH, osgGA::GUIEventAdapter::RELEASE}) {
      auto e = at(type, r);
      e->setModKeyMask(static_cast<unsigned>(modifiers));
      send(e);
    }
  };
  click(*field);
  for (char c : std::string("ulna")) send(test::keyEvent(c));
  click(*new_bone);
  EXPECT_EQ(controller.currentBone(), "ulna") << controller.status();
  const Vec3 seed = knee.interior_seeds.front().points_lps_mm.front();
  view.setCrosshair(seed);
  scene.showSlices(view, **opened);
  const VolumeGeometry& g = knee.ct.geometry;
  const auto [w, h] = osgkit::sliceSize(g, osgkit::SliceAxis::Axial);
  const auto [column, row] = osgkit::pixelOfVoxel(g, osgkit::SliceAxis::Axial, nearestVoxel(g, seed));
  const auto [x, y_up] = scene.windowPixelOf(StudioPane::Axial, (column + 0.5) / static_cast<double>(w),
                                             (row + 0.5) / static_cast<double>(h));
  const float px = static_cast<float>(x), py = static_cast<float>(kWindowHeight - y_up);
  click({px, py, px, py}, osgGA::GUIEventAdapter::MODKEY_CTRL);
  ASSERT_FALSE((*opened)->log().empty()) << "the Ctrl+click did not reach the slice: " << controller.status();
  EXPECT_EQ((*opened)->log().back().kind, formats::StudioActionKind::AddSeed);
  EXPECT_EQ((*opened)->log().back().bone, "ulna");
}

TEST(SegmentationNotices, EachWarningAndFlagNamesItsBoneAndWhereItLies) {
  segmentation::SegmentationResult result;
  segmentation::BoneSummary l1, l2;
  l1.name = "L1", l1.voxels = 10, l1.min_lps_mm = {0, 0, 0}, l1.max_lps_mm = {10, 20, 30};
  l2.name = "L2", l2.voxels = 0, l2.flags = {"wide-contact: 612 mm2 with L1"};
  result.bones = {l1, l2};
  result.warnings = {"bone 'L1' is small: 10 voxels", "thresholds switched to the scan's own"};
  const auto notices = segmentationNotices(result);
  ASSERT_EQ(notices.size(), 3u);
  EXPECT_EQ(notices[0].text, "bone 'L1' is small: 10 voxels");
  EXPECT_EQ(notices[0].bone, "L1");
  ASSERT_TRUE(notices[0].centre_lps_mm);
  EXPECT_EQ(*notices[0].centre_lps_mm, (Vec3{5, 10, 15}));
  EXPECT_EQ(notices[1].bone, "");
  EXPECT_FALSE(notices[1].centre_lps_mm);
  EXPECT_EQ(notices[2].text, "L2: wide-contact: 612 mm2 with L1");
  EXPECT_EQ(notices[2].bone, "L2");
  EXPECT_FALSE(notices[2].centre_lps_mm) << "a bone with no voxels has nowhere to go";
}

// The 3D method with a second seed of the femur in the air: the segmentation warns
// that it was ignored, the panel lists the warning, and a real click on it (events
// as the viewer gives them) makes the femur current and centres the slices on it.
TEST(ImGuiInput, AClickOnAWarningGoesToItsBone) {
  const phantom::KneePhantom& knee = test::smallKnee({96, 96, 32});
  segmentation::SegmentationParams params;
  params.method = segmentation::SegmentationMethod::Watershed;
  auto opened = studio::StudioSession::open(knee.ct, params);
  ASSERT_TRUE(opened) << opened.error().message;
  studio::StudioSession& session = **opened;
  const Vec3 femur_seed = knee.interior_seeds.front().points_lps_mm.front();
  ASSERT_TRUE(session.perform(formats::makeAction(formats::StudioActionKind::AddSeed, femur_seed, 0, "femur")));
  ASSERT_TRUE(session.perform(
      formats::makeAction(formats::StudioActionKind::AddSeed, knee.ct.geometry.origin_lps_mm, 0, "femur")));
  auto segmented = session.perform(formats::makeAction(formats::StudioActionKind::Segment));
  ASSERT_TRUE(segmented) << segmented.error().message;
  ASSERT_TRUE(session.lastSegmentation());
  const auto notices = segmentationNotices(*session.lastSegmentation());
  ASSERT_FALSE(notices.empty()) << "no warning of the seed in the air";
  EXPECT_EQ(notices[0].bone, "femur") << notices[0].text;
  ASSERT_TRUE(notices[0].centre_lps_mm) << notices[0].text;

  test::TempDir dir;
  StudioView view(knee.ct.geometry);
  view.setCrosshair(knee.ct.geometry.origin_lps_mm);
  StudioController controller(session, view, studioFilesBeside(dir / "knee.nrrd"));
  controller.setCurrentBone("tibia");
  StudioScene scene(knee.ct.geometry);
  StudioUi ui(controller, scene);
  const osg::ref_ptr<ImGuiLayer>& imgui = ui.imgui;
  const osg::ref_ptr<StudioInput>& input = ui.input;
  const StudioPanels& built = *ui.panels;
  for (int frame = 0; frame < 3; ++frame) imgui->layOut(kWindowWidth, kWindowHeight);
  const auto warning = built.drawnAt("warning 0");
  ASSERT_TRUE(warning) << "the warning is not in the panel";
  IgnoredActions action;
  for (auto type : {osgGA::GUIEventAdapter::PUSH, osgGA::GUIEventAdapter::RELEASE}) {
    auto e = at(type, *warning);
    imgui->handle(*e, action);
    input->handle(*e, action);
  }
  EXPECT_EQ(controller.currentBone(), "femur");
  EXPECT_LT(norm(view.crosshair() - *notices[0].centre_lps_mm), 1e-9);
  EXPECT_NE(controller.status().find(notices[0].text), std::string::npos) << controller.status();
}

TEST(ImGuiInput, ThePanelsFontHasTheEllipsisAndTheSignsTheTextsUse) {
  if (!std::filesystem::exists("/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf")) {
    if (std::getenv("CI"))
      FAIL() << "fonts-dejavu-core is missing (scripts/install-deps.sh installs it), and CI is set";
    GTEST_SKIP() << "DejaVu Sans is not installed";
  }
  ImGuiLayer layer([] {});
  for (unsigned c : {0x2026u, 0x2013u, 0xD7u, 0xB0u, 0x2192u, 0x2265u}) EXPECT_TRUE(layer.fontHas(c)) << std::hex << c;
  EXPECT_TRUE(layer.fontHas('A'));
  EXPECT_FALSE(layer.fontHas(0x4E2Du));  // not asked for: CJK
}

}  // namespace
}  // namespace osteon::studio_app
