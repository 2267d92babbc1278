#include <gtest/gtest.h>

#include "osgkit/BonePicking.h"
#include "support/AnalyticMeshes.h"
#include "support/OsgCameras.h"

namespace osteon::osgkit {
namespace {

class BonePicking : public ::testing::Test {
 protected:
  // Left and right cubes side by side, a third one hidden behind the left one.
  osgkit::InteractiveBoneGraph scene{{test::cubeMesh("left", 10, {-15, 0, 0}), test::cubeMesh("right", 10, {15, 0, 0}),
                                      test::cubeMesh("behind", 10, {-15, 40, 0})}};
  osg::ref_ptr<osg::Camera> camera = test::anteriorCamera();

  std::optional<osgkit::Pick> pickAt(const Vec3& world) {
    const Vec3 ndc = test::ndcOf(*camera, world);
    return osgkit::pickBone(*camera, scene, ndc[0], ndc[1]);
  }
};

TEST_F(BonePicking, TheRayFindsTheBoneUnderTheCursorAndWhereItHitsIt) {
  auto left = pickAt({-15, 0, 0});
  ASSERT_TRUE(left);
  EXPECT_EQ(left->bone, 0u);  // not the one behind it
  // The ray from the eye (0, -200, 0) through the centre meets the front face y = -10
  // at x = -15 · 190 / 200.
  EXPECT_NEAR(left->point_world[0], -14.25, 1e-4);
  EXPECT_NEAR(left->point_world[1], -10, 1e-4);
  EXPECT_NEAR(left->point_world[2], 0, 1e-4);
  auto right = pickAt({18, 0, -7});
  ASSERT_TRUE(right);
  EXPECT_EQ(right->bone, 1u);
}

TEST_F(BonePicking, EmptySpaceAndTheGapPickNothing) {
  EXPECT_FALSE(pickAt({0, 0, 0}));   // the 10 mm gap between the cubes
  EXPECT_FALSE(pickAt({0, 0, 40}));  // above both
}

TEST_F(BonePicking, PickingFollowsTheBonesPose) {
  scene.setPose(1, {kIdentity3, {0, 0, 30}});  // lift the right cube by 30 mm
  EXPECT_FALSE(pickAt({15, -10, 0}));
  auto lifted = pickAt({17, -10, 28});  // off the face's diagonal, where a ray may slip between triangles
  ASSERT_TRUE(lifted);
  EXPECT_EQ(lifted->bone, 1u);
  scene.setPose(0, {kIdentity3, {0, 100, 0}});  // push the left cube behind the third
  auto now = pickAt({-15, 0, 0});
  ASSERT_TRUE(now);
  EXPECT_EQ(now->bone, 2u);
}

}  // namespace
}  // namespace osteon::osgkit
