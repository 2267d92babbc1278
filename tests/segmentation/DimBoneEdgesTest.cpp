#include "segmentation/DimBoneEdges.h"

#include <gtest/gtest.h>

#include "SyntheticCt.h"

namespace osteon::segmentation {
namespace {

using test::distance2d;
using test::makeCt;

GrowthDomain domainOf(const CtVolume& ct) {
  GrowthDomain d;
  d.hu = &ct;
  d.range = {500, 3071};
  return d;
}

RegionVolume claimAbove(const CtVolume& ct, int hu, RegionId id) {
  RegionVolume claim(ct.geometry);
  for (size_t v = 0; v < ct.voxels.size(); ++v) claim.voxels[v] = ct.voxels[v] >= hu ? id : 0;
  return claim;
}

// A vertebra at 3 mm as a fixed threshold sees it: a body whose rim (420 HU) and
// trabecular interior (330 HU) are below the 500 HU threshold, the arch behind it
// above (600 HU), and in front a contrast-filled vessel (160 HU) against the rim,
// in soft tissue (40 HU).
CtVolume dimVertebra() {
  return makeCt({40, 40, 3}, [](int64_t i, int64_t j, int64_t) {
    const double r = distance2d(i, j, 20, 16);
    if (r <= 9) return r >= 7 ? 420 : 330;
    if (i >= 18 && i <= 22 && j >= 25 && j <= 33) return 600;  // the arch
    if (distance2d(i, j, 20, 3) <= 3) return 160;              // the vessel
    return 40;
  });
}

TEST(DimBoneEdges, TheDimBodyJoinsItsBrightArchTheVesselAgainstItDoesNot) {
  const CtVolume ct = dimVertebra();
  RegionVolume claim = claimAbove(ct, 500, 1);
  ASSERT_EQ(claim.at(20, 16, 1), 0);
  const int64_t added = growDimBoneEdges(domainOf(ct), claim, {40, 151, 3});
  EXPECT_GT(added, 0);
  for (int64_t k = 0; k < 3; ++k)
    for (int64_t j = 0; j < 40; ++j)
      for (int64_t i = 0; i < 40; ++i) {
        const bool body = distance2d(i, j, 20, 16) <= 9;
        const bool arch = i >= 18 && i <= 22 && j >= 25 && j <= 33;
        EXPECT_EQ(claim.at(i, j, k), body || arch ? 1 : 0) << i << "," << j << "," << k;
      }
}

TEST(DimBoneEdges, NothingJoinsBelowTheFloor) {
  const CtVolume ct = dimVertebra();
  RegionVolume claim = claimAbove(ct, 500, 1);
  growDimBoneEdges(domainOf(ct), claim, {40, 350, 3});  // the trabecular interior is below 350
  EXPECT_EQ(claim.at(20, 16, 1), 0);
  EXPECT_EQ(claim.at(20, 8, 1), 1) << "the rim";
}

// Two vertebrae across a disc whose endplates partial volume has made bright: in
// slice 1 a dim body (400 HU) beside its own arch (600 HU); in slice 0 the
// vertebra below (600 HU) right under the body's centre. The body is its own
// arch's, though the bone below touches its centre first.
TEST(DimBoneEdges, ABoneKeepsItsOwnSliceAgainstTheNeighbourAcrossTheDisc) {
  const CtVolume ct = makeCt({30, 30, 2}, [](int64_t i, int64_t j, int64_t k) {
    if (k == 0) return distance2d(i, j, 15, 15) <= 3 ? 600 : 40;
    if (distance2d(i, j, 15, 15) <= 8) return 400;
    return i >= 13 && i <= 17 && j >= 24 && j <= 28 ? 600 : 40;
  });
  RegionVolume claim(ct.geometry);
  for (int64_t j = 0; j < 30; ++j)
    for (int64_t i = 0; i < 30; ++i) {
      if (ct.at(i, j, 0) >= 500) claim.at(i, j, 0) = 2;
      if (ct.at(i, j, 1) >= 500) claim.at(i, j, 1) = 1;
    }
  growDimBoneEdges(domainOf(ct), claim, {40, 151, 1});
  for (int64_t j = 0; j < 30; ++j)
    for (int64_t i = 0; i < 30; ++i)
      if (distance2d(i, j, 15, 15) <= 8) {
        EXPECT_EQ(claim.at(i, j, 1), 1) << i << "," << j;
      }
}

// A bone as a low threshold sees it: a 1000 HU cortex (radius 6–8) round a
// 250 HU trabecular interior, wrapped in a one-voxel partial-volume layer of
// 300 HU (radius 8–9) in 40 HU soft tissue; a threshold of 200 HU takes all of it.
// The layer is below halfway to the cortex (520 HU): soft tissue's side of the edge.
// Voxels of 0.35 mm, a knee CT's.
CtVolume bluntBone(bool cortex_broken) {
  CtVolume ct = makeCt({30, 30, 3}, [=](int64_t i, int64_t j, int64_t) {
    const double r = distance2d(i, j, 15, 15);
    if (r > 9) return 40;
    if (r > 8) return 300;
    if (r > 6 && !(cortex_broken && i > 15 && j >= 14 && j <= 16)) return 1000;
    return r > 6 ? 300 : 250;  // a gap in the cortex reads as partial volume
  });
  ct.geometry.spacing_mm = {0.35, 0.35, 0.35};
  return ct;
}

TEST(TrimBrightBoneEdges, ThePartialVolumeLayerLeavesTheTrabecularInteriorStays) {
  const CtVolume ct = bluntBone(false);
  RegionVolume claim = claimAbove(ct, 200, 1);
  const int64_t removed = trimBrightBoneEdges(ct, claim, {40, 0, 3});
  EXPECT_GT(removed, 0);
  for (int64_t k = 0; k < 3; ++k)
    for (int64_t j = 0; j < 30; ++j)
      for (int64_t i = 0; i < 30; ++i)
        EXPECT_EQ(claim.at(i, j, k), distance2d(i, j, 15, 15) <= 8 ? 1 : 0) << i << "," << j << "," << k;
}

TEST(TrimBrightBoneEdges, ThroughAGapInTheCortexItPeelsOneMillimetreAtMost) {
  const CtVolume ct = bluntBone(true);
  RegionVolume claim = claimAbove(ct, 200, 1);
  trimBrightBoneEdges(ct, claim, {40, 0, 3});
  // The layer's voxel and the gap's outer one go (0.7 mm), the next (1.05 mm) stays.
  EXPECT_EQ(claim.at(24, 15, 1), 0);
  EXPECT_EQ(claim.at(23, 15, 1), 0);
  EXPECT_EQ(claim.at(22, 15, 1), 1);
  EXPECT_EQ(claim.at(21, 15, 1), 1);
  EXPECT_EQ(claim.at(15, 15, 1), 1) << "the interior";
}

TEST(TrimBrightBoneEdges, DimMarrowOpenToTheSurfaceStaysWhenBelowTheKeptLevel) {
  // Through the gap the trim reaches the 250-300 HU interior; with keep_below_hu
  // 320 (a filled bone's interior is below its threshold) it stays, and a
  // deeper reach takes more of it when it may.
  const CtVolume ct = bluntBone(true);
  RegionVolume kept = claimAbove(ct, 200, 1);
  DimEdgeOptions options{40, 0, 3};
  options.keep_below_hu = 320;
  EXPECT_EQ(trimBrightBoneEdges(ct, kept, options), 0);
  EXPECT_EQ(kept.at(24, 15, 1), 1);
  RegionVolume deeper = claimAbove(ct, 200, 1);
  options = DimEdgeOptions{40, 0, 3};
  options.trim_depth_mm = 1.5;
  trimBrightBoneEdges(ct, deeper, options);
  EXPECT_EQ(deeper.at(22, 15, 1), 0) << "1.05 mm deep, within 1.5";
  EXPECT_EQ(deeper.at(20, 15, 1), 1) << "1.75 mm deep";
}

TEST(TrimBrightBoneEdges, AVoxelThickerThanTheLayerIsTheBonesOwnOutline) {
  CtVolume ct = bluntBone(false);
  ct.geometry.spacing_mm = {3, 3, 3};  // the same voxels at 3 mm: each straddles the edge
  RegionVolume claim = claimAbove(ct, 200, 1);
  EXPECT_EQ(trimBrightBoneEdges(ct, claim, {40, 0, 3}), 0);
}

TEST(TrimBrightBoneEdges, AVoxelBetweenTwoBonesOrAtTheBorderIsNoSurface) {
  // Two 1000 HU blocks with a 300 HU column between them, claimed by bone 1 and 2
  // up to row 7; row 8 is soft tissue; 1 mm voxels, so one layer goes.
  const CtVolume ct = makeCt({21, 9, 3}, [](int64_t i, int64_t j, int64_t) {
    return j == 8 ? 40 : i == 10 ? 300 : 1000;
  });
  RegionVolume claim(ct.geometry);
  for (int64_t k = 0; k < 3; ++k)
    for (int64_t j = 0; j < 8; ++j)
      for (int64_t i = 0; i < 21; ++i) claim.at(i, j, k) = i <= 10 ? 1 : 2;
  trimBrightBoneEdges(ct, claim, {40, 0, 3});
  for (int64_t k = 0; k < 3; ++k) {
    EXPECT_EQ(claim.at(10, 7, k), 0) << "against the soft tissue";
    for (int64_t j = 0; j <= 6; ++j) EXPECT_EQ(claim.at(10, j, k), 1) << j << "," << k;
  }
}

}  // namespace
}  // namespace osteon::segmentation
