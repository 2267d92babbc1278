#include "mesh/KeepVolume.h"

#include <gtest/gtest.h>

#include <cmath>

#include "mesh/MarchingCubes.h"
#include "mesh/MeshMetrics.h"
#include "mesh/MeshSmoothing.h"

namespace osteon::mesh {
namespace {

// A ball of radius 6 voxels (1 mm), marched and smoothed: short of its voxels.
struct Ball {
  TriangleMesh mesh;
  double voxel_ml = 0;
};

Ball smoothedBall() {
  VolumeGeometry g;
  g.size = {20, 20, 20};
  g.spacing_mm = {1, 1, 1};
  LabelImage image(g);
  int64_t voxels = 0;
  for (int64_t k = 0; k < 20; ++k)
    for (int64_t j = 0; j < 20; ++j)
      for (int64_t i = 0; i < 20; ++i) {
        const bool in = std::pow(i - 9.5, 2) + std::pow(j - 9.5, 2) + std::pow(k - 9.5, 2) <= 36;
        image.at(i, j, k) = in;
        voxels += in;
      }
  Ball ball{meshLabel(image, {1, "ball", {1, 1, 1}}), static_cast<double>(voxels) / 1000};
  MeshSmoothingParams laplacian;
  laplacian.method = SmoothingMethod::Laplacian;
  laplacian.iterations = 10;
  EXPECT_TRUE(smoothMesh(ball.mesh, laplacian));
  return ball;
}

TEST(KeepVolume, MovesTheSurfaceOutUntilItHoldsTheVoxelsVolume) {
  Ball ball = smoothedBall();
  const double before = enclosedVolumeMl(ball.mesh);
  ASSERT_LT(before, 0.97 * ball.voxel_ml) << "the smoothed ball must have shrunk for this test";
  const VolumeRestoration r = keepVolume(ball.mesh, ball.voxel_ml, 0.5, [](const Point3f&, double) { return true; });
  EXPECT_NEAR(r.volume_before_ml, before, 1e-12);
  EXPECT_NEAR(enclosedVolumeMl(ball.mesh), ball.voxel_ml, 1e-3 * ball.voxel_ml);
  EXPECT_NEAR(r.volume_after_ml, enclosedVolumeMl(ball.mesh), 1e-12);
  // For a sphere, the offset is the difference of the radii of the two volumes.
  auto radius = [](double ml) { return std::cbrt(3 * 1000 * ml / (4 * M_PI)); };
  EXPECT_NEAR(r.offset_mm, radius(ball.voxel_ml) - radius(before), 0.01);
  EXPECT_TRUE(measure(ball.mesh).watertight());
  EXPECT_EQ(r.vertices_held, 0u);
}

TEST(KeepVolume, VerticesHeldStayWhereTheyAreAndTheRestMakeUpForThem) {
  Ball ball = smoothedBall();
  const TriangleMesh original = ball.mesh;
  auto below_the_middle = [](const Point3f& p, double) { return p[2] < 9.5; };
  const VolumeRestoration r = keepVolume(ball.mesh, ball.voxel_ml, 0.5, below_the_middle);
  EXPECT_NEAR(enclosedVolumeMl(ball.mesh), ball.voxel_ml, 1e-3 * ball.voxel_ml);
  EXPECT_GT(r.vertices_held, 0u);
  size_t moved_above = 0, moved_below = 0;
  for (size_t v = 0; v < original.positions.size(); ++v) {
    const bool moved = original.positions[v] != ball.mesh.positions[v];
    (original.positions[v][2] < 9.5 ? moved_below : moved_above) += moved;
  }
  EXPECT_EQ(moved_above, 0u);
  EXPECT_GT(moved_below, 0u);
}

TEST(KeepVolume, LeavesAnOpenMeshAlone) {
  Ball ball = smoothedBall();
  ball.mesh.indices.resize(ball.mesh.indices.size() - 3);  // one triangle less: a hole
  const TriangleMesh open = ball.mesh;
  const VolumeRestoration r = keepVolume(ball.mesh, ball.voxel_ml, 0.5, [](const Point3f&, double) { return true; });
  EXPECT_EQ(r.offset_mm, 0);
  EXPECT_EQ(ball.mesh.positions, open.positions);
}

}  // namespace
}  // namespace osteon::mesh
