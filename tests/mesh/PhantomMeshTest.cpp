// The done-when checks on the default knee phantom's bones (512×512×156).
#include <gtest/gtest.h>

#include "mesh/MarchingCubes.h"
#include "mesh/MeshDistance.h"
#include "mesh/MeshMetrics.h"
#include "mesh/MeshSmoothing.h"
#include "mesh/Simplification.h"
#include "phantom/KneePhantom.h"

namespace osteon::mesh {
namespace {

TEST(PhantomMeshes, ClosedOrientedOnePieceAndTrueToTheVoxels) {
  auto ph = phantom::makeKneePhantom(phantom::PhantomParams{});
  ASSERT_TRUE(ph.ok());
  const LabelledVolume& labels = ph->truth;
  const std::vector<int64_t> counts = countLabels(labels.image);
  const VolumeGeometry& g = labels.image.geometry;
  const double half_voxel = 0.5 * std::min({g.spacing_mm[0], g.spacing_mm[1], g.spacing_mm[2]});
  const std::vector<TriangleMesh> meshes = meshLabels(labels);
  ASSERT_EQ(meshes.size(), 4u);
  for (size_t n = 0; n < meshes.size(); ++n) {
    const std::string& name = meshes[n].name;
    const double voxel_ml = static_cast<double>(counts[labels.table.labels[n].value]) * g.voxelVolumeMm3() / 1000;
    const MeshMetrics raw = measure(meshes[n]);
    EXPECT_TRUE(raw.watertight()) << name;
    EXPECT_EQ(raw.degenerate_triangles, 0) << name;
    EXPECT_EQ(raw.components, 1) << name;
    EXPECT_EQ(raw.euler_characteristic, 2) << name;
    EXPECT_NEAR(raw.volume_ml, voxel_ml, 0.02 * voxel_ml) << name;
    RecordProperty(name + "_raw_volume_change_pct", std::to_string(100 * (raw.volume_ml / voxel_ml - 1)));

    TriangleMesh smooth = meshes[n];
    ASSERT_TRUE(smoothMesh(smooth, {}));  // Taubin, 20 iterations
    const MeshMetrics s = measure(smooth);
    EXPECT_TRUE(s.watertight()) << name;
    EXPECT_NEAR(s.volume_ml, voxel_ml, 0.01 * voxel_ml) << name;
    RecordProperty(name + "_taubin_volume_change_pct", std::to_string(100 * (s.volume_ml / voxel_ml - 1)));

    TriangleMesh simple = smooth;
    ASSERT_TRUE(simplifyMesh(simple, {0.2, 0.0}));
    const MeshMetrics m = measure(simple);
    EXPECT_TRUE(m.watertight()) << name;
    EXPECT_EQ(m.components, 1) << name;
    EXPECT_EQ(m.degenerate_triangles, 0) << name;
    const SurfaceDistance d = symmetricDistance(simple, smooth);
    EXPECT_LT(d.mean_mm, half_voxel) << name;
    RecordProperty(name + "_simplified_mean_distance_mm", std::to_string(d.mean_mm));
  }
}

}  // namespace
}  // namespace osteon::mesh
