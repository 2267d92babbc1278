// Table 1 on the default phantom: segmentation-based meshes against direct
// isosurfacing of the raw CT at the segmentation's own threshold.
#include <gtest/gtest.h>

#include "mesh/ReconstructionReport.h"
#include "phantom/KneePhantom.h"
#include "segmentation/Segmenter.h"

namespace osteon::mesh {
namespace {

TEST(ReconstructionReport, SegmentedBonesNeedFarFewerTrianglesThanTheRawCt) {
  auto ph = phantom::makeKneePhantom(phantom::PhantomParams{});
  ASSERT_TRUE(ph.ok());
  const segmentation::SegmentationParams seg;
  auto prepared = segmentation::prepareCt(ph->ct, seg);
  ASSERT_TRUE(prepared.ok());
  auto bones = segmentation::segmentFromSeeds(*prepared, ph->seeds, seg);
  ASSERT_TRUE(bones.ok());
  const BoneMeshParams params;  // Taubin 20, simplified to 20 %
  auto report = makeReconstructionReport(ph->ct, bones->labels, static_cast<float>(seg.bone_hu.lower), params);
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

TEST(ReconstructionReport, RefusesLabelsOnAnotherGrid) {
  VolumeGeometry g;
  g.size = {4, 4, 4};
  CtVolume ct(g);
  LabelledVolume labels;
  g.size = {4, 4, 5};
  labels.image = LabelImage(g);
  EXPECT_FALSE(makeReconstructionReport(ct, labels, 500, {}).ok());
}

}  // namespace
}  // namespace osteon::mesh
