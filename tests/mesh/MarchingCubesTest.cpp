#include "mesh/MarchingCubes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "mesh/MeshMetrics.h"

namespace osteon::mesh {
namespace {

LabelledVolume labelsFrom(const Index3& size, const Vec3& spacing,
                          const std::function<uint8_t(int64_t, int64_t, int64_t)>& f) {
  VolumeGeometry g;
  g.size = size;
  g.spacing_mm = spacing;
  g.origin_lps_mm = {-10, 5, 20};
  LabelledVolume l;
  l.image = LabelImage(g);
  for (int64_t k = 0; k < size[2]; ++k)
    for (int64_t j = 0; j < size[1]; ++j)
      for (int64_t i = 0; i < size[0]; ++i) l.image.at(i, j, k) = f(i, j, k);
  l.table.labels = {{1, "one", {1, 0, 0}}, {2, "two", {0, 1, 0}}};
  return l;
}

int64_t voxelsOf(const LabelImage& image, uint8_t value) {
  return std::count(image.voxels.begin(), image.voxels.end(), value);
}

void expectClosedSurface(const MeshMetrics& m, int64_t euler = 2) {
  EXPECT_EQ(m.boundary_edges, 0);
  EXPECT_EQ(m.non_manifold_edges, 0);
  EXPECT_EQ(m.misoriented_edges, 0);
  EXPECT_EQ(m.degenerate_triangles, 0);
  EXPECT_EQ(m.components, 1);
  EXPECT_EQ(m.euler_characteristic, euler);
  EXPECT_GT(m.volume_ml, 0) << "normals must point outwards";
}

TEST(MarchingCubes, SingleVoxelIsAClosedOctahedron) {
  const LabelledVolume l = labelsFrom({3, 3, 3}, {1, 1, 1}, [](int64_t i, int64_t j, int64_t k) {
    return static_cast<uint8_t>(i == 1 && j == 1 && k == 1);
  });
  const TriangleMesh mesh = meshLabel(l.image, l.table.labels[0]);
  EXPECT_EQ(mesh.positions.size(), 6u);
  EXPECT_EQ(mesh.triangleCount(), 8u);
  const MeshMetrics m = measure(mesh);
  expectClosedSurface(m);
  EXPECT_NEAR(m.volume_ml * 1000, 4.0 / 3.0 * 0.125, 1e-6);  // octahedron with half-voxel radius
  EXPECT_EQ(mesh.name, "one");
}

TEST(MarchingCubes, BallIsClosedWithVolumeNearItsVoxels) {
  // Anisotropic voxels, the ball touching the volume's faces (closed all the same).
  const LabelledVolume l = labelsFrom({30, 30, 16}, {0.5, 0.5, 1.0}, [](int64_t i, int64_t j, int64_t k) {
    return static_cast<uint8_t>(std::hypot((i - 14.5) * 0.5, (j - 14.5) * 0.5, (k - 7.5) * 1.0) <= 7.6);
  });
  const MeshMetrics m = measure(meshLabel(l.image, l.table.labels[0]));
  expectClosedSurface(m);
  const double voxel_ml = static_cast<double>(voxelsOf(l.image, 1)) * 0.25 / 1000;
  EXPECT_NEAR(m.volume_ml, voxel_ml, 0.05 * voxel_ml);
}

TEST(MarchingCubes, RandomBlobsAreAlwaysWatertightAndOriented) {
  // Noise thresholded into ragged labels exercises every cube case, including the
  // ambiguous faces and cube diagonals.
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> coin(0, 99);
  const LabelledVolume l = labelsFrom(
      {14, 13, 12}, {1, 1, 1}, [&](int64_t, int64_t, int64_t) { return static_cast<uint8_t>(coin(rng) < 45 ? 1 : 0); });
  const MeshMetrics m = measure(meshLabel(l.image, l.table.labels[0]));
  EXPECT_EQ(m.boundary_edges, 0);
  EXPECT_EQ(m.non_manifold_edges, 0);
  EXPECT_EQ(m.misoriented_edges, 0);
  EXPECT_EQ(m.degenerate_triangles, 0);
  EXPECT_GT(m.components, 1);
  EXPECT_GT(m.volume_ml, 0);
}

TEST(MarchingCubes, TorusHasEulerCharacteristicZero) {
  const LabelledVolume l = labelsFrom({30, 30, 10}, {1, 1, 1}, [](int64_t i, int64_t j, int64_t k) {
    const double r = std::hypot(i - 14.5, j - 14.5);
    return static_cast<uint8_t>(std::hypot(r - 9, k - 4.5) <= 3.2);
  });
  expectClosedSurface(measure(meshLabel(l.image, l.table.labels[0])), 0);
}

TEST(MarchingCubes, TouchingLabelsGiveSeparateClosedMeshesInLps) {
  const LabelledVolume l = labelsFrom({12, 8, 8}, {1, 1, 1}, [](int64_t i, int64_t j, int64_t k) {
    if (j < 2 || j > 5 || k < 2 || k > 5 || i < 2 || i > 9) return uint8_t{0};
    return static_cast<uint8_t>(i < 6 ? 1 : 2);
  });
  const std::vector<TriangleMesh> meshes = meshLabels(l);
  ASSERT_EQ(meshes.size(), 2u);
  for (const TriangleMesh& mesh : meshes) {
    const MeshMetrics m = measure(mesh);
    expectClosedSurface(m);
    EXPECT_NEAR(m.volume_ml * 1000, 64, 64 * 0.15);
  }
  EXPECT_EQ(meshes[1].name, "two");
  // Bounding box in LPS: label 1 spans voxels 2..5 → 1.5..5.5 plus the origin.
  float lo = 1e9f, hi = -1e9f;
  for (const Point3f& p : meshes[0].positions) lo = std::min(lo, p[0]), hi = std::max(hi, p[0]);
  EXPECT_FLOAT_EQ(lo, -10 + 1.5f);
  EXPECT_FLOAT_EQ(hi, -10 + 5.5f);
}

TEST(MarchingCubes, IsosurfaceOfACtInterpolatesTheLevel) {
  VolumeGeometry g;
  g.size = {24, 24, 24};
  CtVolume ct(g);
  for (int64_t k = 0; k < 24; ++k)
    for (int64_t j = 0; j < 24; ++j)
      for (int64_t i = 0; i < 24; ++i)
        ct.at(i, j, k) = static_cast<int16_t>(1000 - 100 * std::hypot(i - 11.5, j - 11.5, k - 11.5));
  const TriangleMesh mesh = isosurface(ct, 300.0f);  // the sphere of radius 7
  const MeshMetrics m = measure(mesh);
  expectClosedSurface(m);
  for (const Point3f& p : mesh.positions) EXPECT_NEAR(std::hypot(p[0] - 11.5, p[1] - 11.5, p[2] - 11.5), 7.0, 0.12);
  EXPECT_NEAR(m.volume_ml * 1000, 4.0 / 3.0 * M_PI * 343, 0.03 * 4.0 / 3.0 * M_PI * 343);
}

// Bone up to the volume's faces: the margin beyond them counts as just below the
// level (iso − 1 HU), so the closing faces lie almost a whole voxel out.
TEST(MarchingCubes, IsosurfaceClosesWhereTheLevelReachesTheVolumesFaces) {
  VolumeGeometry g;
  g.size = {6, 6, 6};
  CtVolume ct(g);
  std::fill(ct.voxels.begin(), ct.voxels.end(), int16_t{1000});
  const TriangleMesh mesh = isosurface(ct, 300.0f);
  expectClosedSurface(measure(mesh));
  const double out = (300.0 - 1000.0) / (299.0 - 1000.0);  // along the edge into the margin
  float lowest = 1e9f, highest = -1e9f;
  for (const Point3f& p : mesh.positions)
    for (float c : p) lowest = std::min(lowest, c), highest = std::max(highest, c);
  EXPECT_NEAR(lowest, -out, 1e-4);
  EXPECT_NEAR(highest, 5 + out, 1e-4);
}

}  // namespace
}  // namespace osteon::mesh
