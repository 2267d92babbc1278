// The default phantom (512×512×156): its truth labels meshed step by step; Table 1
// from its own seeds; the phantom segmented (from its own seeds, and with
// automatic seeds, made once per process: ONE_PROCESS in tests/CMakeLists.txt)
// and meshed as `osteon mesh` meshes it: the meshes of bones whose labels touch
// never cross at rest, at 20 % and at full resolution, each stays closed, one
// piece and true to its voxels; and the finished surfaces lie close to the truth.
// (The real CT's: RealCtVertebralBodiesTest.cpp, beside its segmentation.)
#include <gtest/gtest.h>

#include <cstdio>

#include "mesh/BoneMeshing.h"
#include "mesh/MarchingCubes.h"
#include "mesh/MeshDistance.h"
#include "mesh/MeshMetrics.h"
#include "mesh/MeshSmoothing.h"
#include "mesh/ReconstructionReport.h"
#include "mesh/Simplification.h"
#include "phantom/KneePhantom.h"
#include "segmentation/Segmenter.h"
#include "support/MeshesAtRest.h"

namespace osteon::mesh {
namespace {

class SegmentedPhantomMeshes : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    auto made = phantom::makeKneePhantom(phantom::PhantomParams{});
    ASSERT_TRUE(made);
    knee_ = new phantom::KneePhantom(std::move(*made));
    const segmentation::SegmentationParams params;
    auto prepared = segmentation::prepareCt(knee_->ct, params);
    ASSERT_TRUE(prepared);
    auto from_seeds = segmentation::segmentFromSeeds(*prepared, knee_->seeds, params);
    ASSERT_TRUE(from_seeds);
    from_seeds_ = new LabelledVolume(std::move(from_seeds->labels));
    auto automatic = segmentation::segmentAutomatically(*prepared, params);
    ASSERT_TRUE(automatic);
    automatic_ = new LabelledVolume(std::move(automatic->labels));
  }
  static void TearDownTestSuite() {
    delete knee_;
    delete from_seeds_;
    delete automatic_;
  }

  static inline phantom::KneePhantom* knee_ = nullptr;
  static inline LabelledVolume* from_seeds_ = nullptr;
  static inline LabelledVolume* automatic_ = nullptr;
};

TEST_F(SegmentedPhantomMeshes, TruthMeshesAreClosedOrientedOnePieceAndTrueToTheVoxels) {
  const LabelledVolume& labels = knee_->truth;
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

// Table 1 on the phantom segmented from its own seeds: segmentation-based meshes
// against direct isosurfacing of the raw CT at the segmentation's own threshold.
TEST_F(SegmentedPhantomMeshes, SegmentedBonesNeedFarFewerTrianglesThanTheRawCt) {
  const segmentation::SegmentationParams seg;
  const BoneMeshParams params;  // Taubin 20, simplified to 20 %
  auto report = makeReconstructionReport(knee_->ct, *from_seeds_, static_cast<float>(seg.bone_hu.lower), params);
  ASSERT_TRUE(report.ok()) << report.error().message;
  EXPECT_GE(report->finished_reduction_pct, 85.0);
  EXPECT_GT(report->reduction_pct, 0.0);
  EXPECT_GT(report->direct_components, 4) << "direct isosurfacing keeps specks, the table and noise";
  EXPECT_GT(report->direct_triangles_off_bone, 0);
  RecordProperty("reduction_pct", std::to_string(report->reduction_pct));
  RecordProperty("finished_reduction_pct", std::to_string(report->finished_reduction_pct));
  ASSERT_EQ(report->bones.size(), 4u);
  for (const BoneReport& b : report->bones) {
    EXPECT_TRUE(b.raw.watertight()) << b.name;
    EXPECT_TRUE(b.finished.watertight()) << b.name;
    EXPECT_EQ(b.finished.components, 1) << b.name;
    EXPECT_EQ(b.finished.euler_characteristic, 2) << b.name;
    EXPECT_NEAR(b.finished.volume_ml, b.voxel_volume_ml, 0.01 * b.voxel_volume_ml) << b.name;
  }
}

TEST_F(SegmentedPhantomMeshes, TouchingBonesNeverCrossAtRestAtTwentyPercentAndFullResolution) {
  for (double ratio : {0.2, 1.0}) {
    test::expectNoCrossingAtRest(*from_seeds_, ratio, "from the phantom's seeds");
    test::expectNoCrossingAtRest(*automatic_, ratio, "automatic seeds");
  }
}

TEST_F(SegmentedPhantomMeshes, FinishedSurfacesLieWithinAFifthOfAMillimetreOfTheTruth) {
  auto bones = meshBones(*from_seeds_, BoneMeshParams{});
  ASSERT_TRUE(bones);
  for (const TriangleMesh& finished : bones->meshes) {
    const LabelInfo* truth = knee_->truth.table.findByName(finished.name);
    ASSERT_NE(truth, nullptr) << finished.name;
    const SurfaceDistance d = vertexToSurfaceDistance(finished, meshLabel(knee_->truth.image, *truth));
    std::printf("%s: finished mesh to the truth labels' surface: mean %.3f, 95th percentile %.3f, max %.3f mm\n",
                finished.name.c_str(), d.mean_mm, d.p95_mm, d.max_mm);
    RecordProperty(finished.name + "_mean_mm", std::to_string(d.mean_mm));
    RecordProperty(finished.name + "_p95_mm", std::to_string(d.p95_mm));
    EXPECT_LE(d.mean_mm, 0.2) << finished.name;
    EXPECT_LE(d.p95_mm, 0.5) << finished.name;
  }
}

}  // namespace
}  // namespace osteon::mesh
