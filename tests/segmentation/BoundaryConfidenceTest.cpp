// Confidence (BoundaryConfidence.h) on a made image with a known ambiguous
// boundary: a bright block whose outer layer reads exactly at the threshold. The
// layer is the doubtful voxels, the block's core and the soft tissue are certain.
#include "segmentation/BoundaryConfidence.h"

#include <gtest/gtest.h>

#include "SyntheticCt.h"

namespace osteon::segmentation {
namespace {

bool inBox(int64_t i, int64_t j, int64_t k, int64_t lo, int64_t hi) {
  return i >= lo && i <= hi && j >= lo && j <= hi && k >= lo && k <= hi;
}

TEST(BoundaryConfidence, TheLayerAtTheThresholdIsDoubtfulAndTheRestCertain) {
  // A 1200 HU core 8..21 in a one-voxel layer at 500 HU (7 and 22), in 40 HU soft tissue.
  const CtVolume ct = test::makeCt({30, 30, 30}, [](int64_t i, int64_t j, int64_t k) {
    if (inBox(i, j, k, 8, 21)) return 1200;
    return inBox(i, j, k, 7, 22) ? 500 : 40;
  });
  for (const SegmentationMethod method : {SegmentationMethod::Paper, SegmentationMethod::Watershed}) {
    SegmentationParams params;
    params.method = method;
    params.smoothing.iterations = 0;
    params.restrict_to_body = false;
    params.thresholds = ThresholdMode::Fixed;
    params.bone_hu.lower = 500;  // the layer is bone at exactly this threshold
    params.dim_edge_reach_mm = 0;
    auto prepared = prepareCt(ct, params);
    ASSERT_TRUE(prepared.ok());
    BoneSeeds seed;
    seed.name = "block";
    seed.points_lps_mm = {prepared->smoothed.geometry.indexToLps({15, 15, 15})};
    auto base = segmentFromSeeds(*prepared, {seed}, params);
    ASSERT_TRUE(base.ok()) << base.error().message;
    const BoundaryConfidence c = boundaryConfidence(*prepared, {seed}, params, *base);
    EXPECT_EQ(c.runs, 3);
    for (int64_t k = 0; k < 30; ++k)
      for (int64_t j = 0; j < 30; ++j)
        for (int64_t i = 0; i < 30; ++i) {
          const bool layer = inBox(i, j, k, 7, 22) && !inBox(i, j, k, 8, 21);
          ASSERT_EQ(c.percent.at(i, j, k) < 100, layer) << i << "," << j << "," << k << " method " << int(method);
        }
    ASSERT_EQ(c.bones.size(), 1u);
    // Every run keeps the core (14³); one of them adds the layer (16³).
    EXPECT_NEAR(c.bones.front().score, 14.0 * 14 * 14 / (16.0 * 16 * 16), 1e-9);
  }
}

}  // namespace
}  // namespace osteon::segmentation
