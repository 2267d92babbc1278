// Confidence (BoundaryConfidence.h) on made images with a known ambiguous
// boundary: a bright block whose outer layer reads exactly at the threshold (the
// layer is the doubtful voxels, the block's core and the soft tissue certain), and
// a bar two seeds share, whose split moves with the clicks.
#include "segmentation/BoundaryConfidence.h"

#include <gtest/gtest.h>

#include "SyntheticCt.h"

namespace osteon::segmentation {
namespace {

// The made images' parameters: no smoothing, no body mask, fixed thresholds, no dim edges.
SegmentationParams plainParams(SegmentationMethod method) {
  SegmentationParams params;
  params.method = method;
  params.smoothing.iterations = 0;
  params.restrict_to_body = false;
  params.thresholds = ThresholdMode::Fixed;
  params.dim_edge_reach_mm = 0;
  return params;
}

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
    SegmentationParams params = plainParams(method);
    params.bone_hu.lower = 500;  // the layer is bone at exactly this threshold
    auto prepared = prepareCt(ct, params);
    ASSERT_TRUE(prepared.ok());
    BoneSeeds seed;
    seed.name = "block";
    seed.points_lps_mm = {prepared->smoothed.geometry.indexToLps({15, 15, 15})};
    auto base = segmentFromSeeds(*prepared, {seed}, params);
    ASSERT_TRUE(base.ok()) << base.error().message;
    const BoundaryConfidence c = boundaryConfidence(*prepared, {seed}, params, *base);
    EXPECT_EQ(c.runs, 5);  // the run, the threshold down and up, the seed moved twice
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

TEST(BoundaryConfidence, WhereTwoBonesSeedsSplitABarMovesWithTheSeedsAndIsDoubtful) {
  // A uniform 1200 HU bar (x = 2..41, 5 voxels across) in 40 HU soft tissue, 1 mm
  // voxels; bones a and b seeded at x = 10 and 33. No threshold moves its outline,
  // so only the seeds' moves can make a voxel doubtful: moved 5 mm (to x = 5 and
  // 28, the nearest points that far and 2 mm inside) the fronts meet 5 mm nearer a.
  const CtVolume ct = test::makeCt({44, 9, 9}, [](int64_t i, int64_t j, int64_t k) {
    return i >= 2 && i <= 41 && j >= 2 && j <= 6 && k >= 2 && k <= 6 ? 1200 : 40;
  });
  for (const SegmentationMethod method : {SegmentationMethod::Paper, SegmentationMethod::Watershed}) {
    const SegmentationParams params = plainParams(method);
    auto prepared = prepareCt(ct, params);
    ASSERT_TRUE(prepared.ok());
    const VolumeGeometry& g = prepared->smoothed.geometry;
    BoneSeeds a{"a", {g.indexToLps({10, 4, 4})}, std::nullopt, {}};
    BoneSeeds b{"b", {g.indexToLps({33, 4, 4})}, std::nullopt, {}};
    auto base = segmentFromSeeds(*prepared, {a, b}, params);
    ASSERT_TRUE(base.ok()) << base.error().message;
    SegmentationParams fixed_seeds = params;
    fixed_seeds.confidence.seed_moves = 0;
    const BoundaryConfidence still = boundaryConfidence(*prepared, {a, b}, fixed_seeds, *base);
    const BoundaryConfidence moved = boundaryConfidence(*prepared, {a, b}, params, *base);
    EXPECT_EQ(moved.runs, 5);
    int64_t doubtful_in_middle = 0;
    for (int64_t k = 2; k <= 6; ++k)
      for (int64_t j = 2; j <= 6; ++j)
        for (int64_t i = 2; i <= 41; ++i) {
          ASSERT_EQ(still.percent.at(i, j, k), 100) << i << "," << j << "," << k << " method " << int(method);
          if (i <= 8 || i >= 35) {
            ASSERT_EQ(moved.percent.at(i, j, k), 100) << i << " method " << int(method);
          }
          doubtful_in_middle += i >= 14 && i <= 29 && moved.percent.at(i, j, k) < 100;
        }
    EXPECT_GE(doubtful_in_middle, 25) << "a slab of the bar at least, method " << int(method);
  }
}

}  // namespace
}  // namespace osteon::segmentation
