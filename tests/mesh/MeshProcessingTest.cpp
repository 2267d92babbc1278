#include <gtest/gtest.h>

#include <cmath>

#include "mesh/MarchingCubes.h"
#include "mesh/MeshDistance.h"
#include "mesh/MeshMetrics.h"
#include "mesh/MeshSmoothing.h"
#include "mesh/Simplification.h"

namespace osteon::mesh {
namespace {

// A voxelised ball of radius 10 mm in 0.5 mm voxels.
LabelledVolume ball() {
  VolumeGeometry g;
  g.size = {48, 48, 48};
  g.spacing_mm = {0.5, 0.5, 0.5};
  LabelledVolume l;
  l.image = LabelImage(g);
  for (int64_t k = 0; k < 48; ++k)
    for (int64_t j = 0; j < 48; ++j)
      for (int64_t i = 0; i < 48; ++i)
        l.image.at(i, j, k) = std::hypot(i - 23.5, j - 23.5, k - 23.5) * 0.5 <= 10 ? 1 : 0;
  l.table.labels = {{1, "ball", {1, 1, 1}}};
  return l;
}

double voxelMl(const LabelledVolume& l) {
  return static_cast<double>(std::count(l.image.voxels.begin(), l.image.voxels.end(), 1)) *
         l.image.geometry.voxelVolumeMm3() / 1000;
}

TEST(MeshSmoothing, TaubinKeepsTheVolumeWhereLaplacianShrinks) {
  const LabelledVolume l = ball();
  const TriangleMesh raw = meshLabels(l)[0];
  TriangleMesh laplacian = raw, taubin = raw;
  ASSERT_TRUE(smoothMesh(laplacian, {SmoothingMethod::Laplacian, 20, 0.5, 0}));
  ASSERT_TRUE(smoothMesh(taubin, {SmoothingMethod::Taubin, 20, 0.5, -0.53}));
  const double before = enclosedVolumeMl(raw), voxels = voxelMl(l);
  EXPECT_NEAR(before, voxels, 0.02 * voxels);
  EXPECT_LT(enclosedVolumeMl(laplacian), 0.97 * before);
  EXPECT_NEAR(enclosedVolumeMl(taubin), voxels, 0.01 * voxels);
  EXPECT_TRUE(measure(taubin).watertight());
  // Smoother: vertices closer to the true sphere than the staircase was.
  auto roughness = [](const TriangleMesh& m) {
    double sum = 0;
    for (const Point3f& p : m.positions) sum += std::abs(std::hypot(p[0] - 11.75, p[1] - 11.75, p[2] - 11.75) - 10);
    return sum / static_cast<double>(m.positions.size());
  };
  EXPECT_LT(roughness(taubin), 0.6 * roughness(raw));
}

TEST(MeshSmoothing, ParametersOutsideTheirRangesAreRefusedAndTheMeshLeftAlone) {
  const TriangleMesh raw = meshLabels(ball())[0];
  const MeshSmoothingParams bad[] = {{SmoothingMethod::Taubin, 20, 0.5, -0.4},  // |mu| < lambda: shrinks
                                     {SmoothingMethod::Taubin, 20, 0.5, 0.3},   // mu must inflate
                                     {SmoothingMethod::Laplacian, 20, 1.5, 0},  // lambda beyond 1
                                     {SmoothingMethod::Laplacian, -1, 0.5, 0}};
  for (const MeshSmoothingParams& p : bad) {
    TriangleMesh m = raw;
    const Status s = smoothMesh(m, p);
    ASSERT_FALSE(s.ok());
    EXPECT_NE(s.error().message.find("mesh smoothing"), std::string::npos) << s.error().message;
    EXPECT_EQ(m.positions, raw.positions);
  }
}

TEST(Simplification, ParametersOutsideTheirRangesAreRefusedAndTheMeshLeftAlone) {
  const TriangleMesh raw = meshLabels(ball())[0];
  const SimplificationParams bad[] = {{0, 0}, {1.5, 0}, {-0.2, 0}, {0.2, -1}};
  for (const SimplificationParams& p : bad) {
    TriangleMesh m = raw;
    const auto r = simplifyMesh(m, p);
    ASSERT_FALSE(r);
    EXPECT_NE(r.error().message.find("mesh simplification"), std::string::npos) << r.error().message;
    EXPECT_EQ(m.indices, raw.indices);
  }
}

TEST(Simplification, TwentyPercentStaysWatertightAndClose) {
  const LabelledVolume l = ball();
  TriangleMesh full = meshLabels(l)[0];
  ASSERT_TRUE(smoothMesh(full, {}));
  TriangleMesh simple = full;
  const SimplificationResult r = *simplifyMesh(simple, {0.2, 0.0});
  EXPECT_LE(r.triangles_after, r.triangles_before / 5 + 2);
  EXPECT_GE(r.triangles_after, r.triangles_before / 6);
  const MeshMetrics m = measure(simple);
  EXPECT_TRUE(m.watertight());
  EXPECT_EQ(m.components, 1);
  EXPECT_EQ(m.euler_characteristic, 2);
  EXPECT_EQ(static_cast<size_t>(m.vertices), simple.positions.size()) << "unused vertices dropped";
  const SurfaceDistance d = symmetricDistance(simple, full);
  EXPECT_LT(d.mean_mm, 0.25);  // half a voxel
}

TEST(MeshDistance, ExactForAPointAboveATriangle) {
  TriangleMesh tri;
  tri.positions = {{0, 0, 0}, {10, 0, 0}, {0, 10, 0}};
  tri.indices = {0, 1, 2};
  TriangleMesh points;
  points.positions = {{1, 1, 2}, {20, 0, 0}};
  const SurfaceDistance d = vertexToSurfaceDistance(points, tri);
  EXPECT_NEAR(d.max_mm, 10, 1e-9);
  EXPECT_NEAR(d.mean_mm, 6, 1e-9);
}

}  // namespace
}  // namespace osteon::mesh
