// The stylus in the stereo seed view, without a window: where its tip places a
// seed on the slice planes, and what its buttons do to the session's seeds.
#include <gtest/gtest.h>

#include "SeedPointing.h"
#include "StudioController.h"
#include "StylusSeedTool.h"
#include "support/SmallKnee.h"
#include "support/TempDir.h"

namespace osteon::studio_app {
namespace {

using Kind = formats::StudioActionKind;

// 10 × 20 × 30 voxels of 1 × 2 × 3 mm, voxel (0, 0, 0) at LPS (0, 0, 0): the
// planes through voxel (4, 10, 15) lie at x = 4, y = 20, z = 45 mm.
VolumeGeometry grid() {
  VolumeGeometry g;
  g.size = {10, 20, 30};
  g.spacing_mm = {1, 2, 3};
  return g;
}
const Vec3 kCrosshair{4.2, 19.6, 45.9};  // in voxel (4, 10, 15)

TEST(SeedPointing, TheTipGoesOntoTheNearestPlaneWithinReach) {
  // 1.5 mm off the sagittal plane, 6 mm off the coronal, 12 mm off the axial.
  auto on = pointOnNearestPlane({5.5, 14, 33}, kCrosshair, grid(), 10);
  ASSERT_TRUE(on);
  EXPECT_EQ(*on, (Vec3{4, 14, 33}));
  // Nearer the axial plane than the others.
  on = pointOnNearestPlane({8, 30, 47}, kCrosshair, grid(), 10);
  ASSERT_TRUE(on);
  EXPECT_EQ(*on, (Vec3{8, 30, 45}));
}

TEST(SeedPointing, NoPointOffEveryPlaneOrOutsideTheVolume) {
  EXPECT_FALSE(pointOnNearestPlane({0, 0, 0}, kCrosshair, grid(), 3));        // 4, 20 and 45 mm off
  EXPECT_FALSE(pointOnNearestPlane({4.5, 45, 10}, kCrosshair, grid(), 10));   // on x = 4, but y past the last voxel
  EXPECT_TRUE(pointOnNearestPlane({4.5, 38.5, 10}, kCrosshair, grid(), 10));  // inside the last voxel's half
  // A crosshair outside the volume: its planes are the nearest slices inside.
  // Here the sagittal plane is the last, at x = 9 mm; the others lie 7 and 14 mm off.
  auto on = pointOnNearestPlane({9.4, 13, 20}, {40, 5, 5}, grid(), 4);
  ASSERT_TRUE(on);
  EXPECT_EQ(*on, (Vec3{9, 13, 20}));
}

TEST(SeedPointing, PointingAtASeedCyclesItsState) {
  segmentation::SessionSeed seed;
  seed.seed.lps_mm = {1, 2, 3};
  formats::StudioAction a = toggleSeedAction(seed, "femur");
  EXPECT_EQ(a.kind, Kind::AcceptNear);
  EXPECT_EQ(a.bone, "femur");
  EXPECT_EQ(a.at_lps_mm, seed.seed.lps_mm);
  seed.state = SeedState::Accepted;
  EXPECT_EQ(toggleSeedAction(seed, "femur").kind, Kind::DiscardNear);
  seed.state = SeedState::Discarded;
  a = toggleSeedAction(seed, "tibia");
  EXPECT_EQ(a.kind, Kind::AddSeed);
  EXPECT_EQ(a.bone, "tibia");
}

class StylusSeedToolTest : public ::testing::Test {
 protected:
  void SetUp() override {
    auto opened = studio::StudioSession::open(test::smallKnee({96, 96, 64}).ct, segmentation::SegmentationParams{});
    ASSERT_TRUE(opened) << opened.error().message;
    session = std::move(*opened);
    view = std::make_unique<StudioView>(session->ct().smoothed.geometry);
    controller = std::make_unique<StudioController>(*session, *view, StudioFiles{{}, {}, dir / "knee.session.json"});
    controller->setCurrentBone("femur");
    tool = std::make_unique<StylusSeedTool>(*controller);
  }
  // The stylus at `tip` (world = display space here), its buttons as given.
  void stylusAt(const Vec3& tip, double big, bool small) {
    device::DeviceState state;
    state.connected = true;
    state.stylus = Pose{kIdentity3, tip};
    state.big_button = big;
    state.small_button = small;
    tool->update(state, osg::Matrixd::identity());
  }
  std::vector<segmentation::SessionSeed> seeds() const {
    std::vector<segmentation::SessionSeed> all;
    for (size_t id : session->seeds().ids()) all.push_back(*session->seeds().seed(id));
    return all;
  }

  test::TempDir dir;
  std::unique_ptr<studio::StudioSession> session;
  std::unique_ptr<StudioView> view;
  std::unique_ptr<StudioController> controller;
  std::unique_ptr<StylusSeedTool> tool;
};

TEST_F(StylusSeedToolTest, TheBigButtonPlacesOneSeedPerPressOnThePlaneAtTheTip) {
  const VolumeGeometry& g = session->ct().smoothed.geometry;
  const Vec3 on_axial = view->crosshair() + Vec3{12, -11, 0};
  const Vec3 tip = on_axial + Vec3{0, 0, 0.4 * g.spacing_mm[2]};  // a little above the axial plane
  stylusAt(tip, 0, false);
  ASSERT_TRUE(tool->tip());
  EXPECT_EQ(*tool->tip(), tip);
  EXPECT_TRUE(seeds().empty());
  stylusAt(tip, 0.8, false);  // pressed
  stylusAt(tip, 1.0, false);  // held: no second seed
  stylusAt(tip, 0.2, false);  // released (below the held pressure)
  auto placed = seeds();
  ASSERT_EQ(placed.size(), 1u);
  EXPECT_EQ(placed[0].state, SeedState::Accepted);
  EXPECT_EQ(placed[0].bone, "femur");
  const auto expected = pointOnNearestPlane(tip, view->crosshair(), g);
  ASSERT_TRUE(expected);
  EXPECT_NEAR(norm(placed[0].seed.lps_mm - *expected), 0, 1e-9);
  EXPECT_NEAR(std::abs(placed[0].seed.lps_mm[2] - on_axial[2]), 0, g.spacing_mm[2] / 2 + 1e-9);
  // The log holds it as the studio's own action: replayable, undoable, saved.
  ASSERT_EQ(session->log().size(), 1u);
  EXPECT_EQ(session->log()[0].kind, Kind::AddSeed);
  EXPECT_TRUE(std::filesystem::exists(dir / "knee.session.json"));

  stylusAt(tip + Vec3{15, -15, 40}, 1.0, false);  // pressed again far off every plane
  EXPECT_EQ(seeds().size(), 1u);
  EXPECT_NE(controller->status().find("not within 10 mm of a plane"), std::string::npos) << controller->status();
}

TEST_F(StylusSeedToolTest, TheSmallButtonCyclesTheStateOfTheSeedAtTheTip) {
  const Vec3 tip = view->crosshair() + Vec3{5, 5, 0};
  stylusAt(tip, 1, false);
  stylusAt(tip, 0, false);
  ASSERT_EQ(seeds().size(), 1u);
  const Vec3 near_it = seeds()[0].seed.lps_mm + Vec3{3, 0, 2};  // within the 8 mm reach
  stylusAt(near_it, 0, true);
  stylusAt(near_it, 0, true);  // still down: one change
  EXPECT_EQ(seeds()[0].state, SeedState::Discarded);
  stylusAt(near_it, 0, false);
  stylusAt(near_it, 0, true);  // a discarded seed is placed again, in the current bone
  auto now = seeds();
  ASSERT_FALSE(now.empty());
  EXPECT_EQ(std::count_if(now.begin(), now.end(), [](const auto& s) { return s.state == SeedState::Accepted; }), 1);
  controller->request(formats::makeAction(Kind::Undo));  // each press was one undo step
  now = seeds();
  EXPECT_EQ(std::count_if(now.begin(), now.end(), [](const auto& s) { return s.state == SeedState::Accepted; }), 0);

  stylusAt(tip + Vec3{0, 60, 0}, 0, false);
  stylusAt(tip + Vec3{0, 60, 0}, 0, true);  // nothing within reach
  EXPECT_NE(controller->status().find("no seed within 8 mm"), std::string::npos) << controller->status();
}

TEST_F(StylusSeedToolTest, AnUntrackedStylusHidesItsCursorAndDoesNothing) {
  device::DeviceState lost;
  lost.big_button = 1;
  tool->update(lost, osg::Matrixd::identity());
  EXPECT_FALSE(tool->tip());
  EXPECT_EQ(tool->cursor()->getNodeMask(), 0u);
  EXPECT_TRUE(seeds().empty());
}

}  // namespace
}  // namespace osteon::studio_app
