// The tracked stylus on the bones: what its ray points at glows before a grab,
// and the big button grabs exactly that bone.
#include <gtest/gtest.h>

#include "StylusInteraction.h"
#include "osgkit/BoneGraphFollower.h"
#include "support/AnalyticMeshes.h"

namespace osteon::viewer {
namespace {

class StylusInteractionTest : public ::testing::Test {
 protected:
  // Two cubes of 20 mm at x = ∓15; display space is the world here.
  std::vector<TriangleMesh> bones{test::cubeMesh("left", 10, {-15, 0, 0}), test::cubeMesh("right", 10, {15, 0, 0})};
  osgkit::InteractiveBoneGraph graph{bones};
  editing::BoneEditor editor{osgkit::editedBones(graph)};
  osgkit::BoneGraphFollower follower{editor, graph};
  StylusInteraction stylus{graph, editor};

  // The stylus 200 mm in front (+z) of x, pointing along −z at the cubes' plane.
  void pointFrom(double x, double big_button = 0) {
    device::DeviceState s;
    s.connected = true;
    s.stylus = Pose{kIdentity3, {x, 0, 200}};
    s.big_button = big_button;
    stylus.update(s, osg::Matrixd::identity());
  }
};

TEST_F(StylusInteractionTest, TheBoneTheRayPointsAtGlowsBeforeAnyGrab) {
  pointFrom(15);
  EXPECT_EQ(stylus.pointedAt(), std::optional<size_t>(1));
  EXPECT_EQ(graph.glow(1), osgkit::InteractiveBoneGraph::kHoverGlow);
  EXPECT_EQ(graph.glow(0), 0.0f);
  EXPECT_EQ(editor.selected(), std::nullopt);  // pointing selects nothing
  pointFrom(-15);
  EXPECT_EQ(stylus.pointedAt(), std::optional<size_t>(0));
  EXPECT_EQ(graph.glow(1), 0.0f);
  pointFrom(0);  // between the cubes: nothing
  EXPECT_EQ(stylus.pointedAt(), std::nullopt);
  EXPECT_EQ(graph.glow(0), 0.0f);

  device::DeviceState lost;
  pointFrom(15);
  stylus.update(lost, osg::Matrixd::identity());
  EXPECT_EQ(stylus.pointedAt(), std::nullopt);  // no stylus, no hover
}

TEST_F(StylusInteractionTest, TheBigButtonGrabsTheBonePointedAtWhichThenGlowsAsSelected) {
  pointFrom(15);
  pointFrom(15, 1);
  EXPECT_EQ(stylus.grabbed(), std::optional<size_t>(1));
  EXPECT_EQ(editor.selected(), std::optional<size_t>(1));
  EXPECT_EQ(graph.glow(1), osgkit::InteractiveBoneGraph::kSelectedGlow);
  pointFrom(25, 1);  // carried 10 mm to the right
  pointFrom(25, 0);
  EXPECT_EQ(stylus.grabbed(), std::nullopt);
  EXPECT_NEAR(editor.pose(1).translation_mm[0], 10, 1e-9);
  EXPECT_EQ(editor.history().undoCount(), 1u);
}

}  // namespace
}  // namespace osteon::viewer
