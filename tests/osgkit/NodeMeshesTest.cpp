// OSG nodes back to core meshes: any loaded model, and our own bone graphs.
#include <gtest/gtest.h>

#include <osg/Geode>
#include <osg/Geometry>
#include <osg/MatrixTransform>

#include "osgkit/BoneGraph.h"
#include "osgkit/NodeMeshes.h"
#include "support/AnalyticMeshes.h"

namespace osteon::osgkit {
namespace {

osg::ref_ptr<osg::Vec3Array> points(const std::vector<osg::Vec3>& p) { return new osg::Vec3Array(p.begin(), p.end()); }

TEST(NodeMeshes, StripsUnderATransformComeBackAsWeldedWorldTriangles) {
  // A unit square as a 4-vertex strip, moved by (10, 0, 0), plus the same square
  // again as two separate triangles (6 vertices) that must weld onto it.
  osg::ref_ptr<osg::Geometry> strip = new osg::Geometry;
  strip->setVertexArray(points({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}}));
  strip->addPrimitiveSet(new osg::DrawArrays(GL_TRIANGLE_STRIP, 0, 4));
  osg::ref_ptr<osg::Geometry> soup = new osg::Geometry;
  soup->setVertexArray(points({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}));
  soup->addPrimitiveSet(new osg::DrawArrays(GL_TRIANGLES, 0, 6));
  auto colour = new osg::Vec4Array(1);
  (*colour)[0].set(0.25f, 0.5f, 0.75f, 1);
  soup->setColorArray(colour, osg::Array::BIND_OVERALL);
  osg::ref_ptr<osg::Geode> geode = new osg::Geode;
  geode->addDrawable(strip);
  geode->addDrawable(soup);
  osg::ref_ptr<osg::MatrixTransform> moved = new osg::MatrixTransform(osg::Matrix::translate(10, 0, 0));
  moved->addChild(geode);

  bool has_colour = false;
  const TriangleMesh mesh = meshOfNode(*moved, "square", &has_colour);
  EXPECT_EQ(mesh.name, "square");
  EXPECT_EQ(mesh.triangleCount(), 4u);
  EXPECT_EQ(mesh.positions.size(), 4u);  // all six soup vertices welded onto the strip's four
  for (const Point3f& p : mesh.positions) EXPECT_TRUE(p[0] == 10 || p[0] == 11);
  EXPECT_TRUE(has_colour);
  EXPECT_FLOAT_EQ(static_cast<float>(mesh.color[1]), 0.5f);
}

TEST(NodeMeshes, ABoneGraphRoundTripsItsMeshesExactly) {
  const std::vector<TriangleMesh> bones = {test::cubeMesh("a", 3), test::cubeMesh("b", 2, {10, 0, 0})};
  const auto back = meshesOfBoneGraph(*makeBoneGraph(bones));
  ASSERT_EQ(back.size(), 2u);
  for (size_t n = 0; n < 2; ++n) {
    EXPECT_EQ(back[n].name, bones[n].name);
    EXPECT_EQ(back[n].positions, bones[n].positions);
    EXPECT_EQ(back[n].indices, bones[n].indices);
  }
}

}  // namespace
}  // namespace osteon::osgkit
