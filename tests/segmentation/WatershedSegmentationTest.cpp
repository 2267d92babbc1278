// The 3D method (segmentation.method: watershed): the filled bone mask, its
// structures cut at thin contacts, the finer working grid, and the invariants a
// user relies on whatever the scan: seeds in dim marrow are bone, a bone never
// takes another seeded bone, and a seed that fails names its bone and spares the others.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "SyntheticCt.h"
#include "segmentation/BoneStructures.h"
#include "segmentation/FilledBoneMask.h"
#include "segmentation/Segmenter.h"
#include "segmentation/WorkingGrid.h"

namespace osteon::segmentation {
namespace {

constexpr int kSoft = 40, kCortex = 1200, kMarrow = -40;

bool inBox(int64_t i, int64_t j, int64_t k, const Index3& lo, const Index3& hi) {
  return i >= lo[0] && i <= hi[0] && j >= lo[1] && j <= hi[1] && k >= lo[2] && k <= hi[2];
}

// A hollow box: a 2-voxel cortex around marrow.
int hollowBox(int64_t i, int64_t j, int64_t k, const Index3& lo, const Index3& hi) {
  if (!inBox(i, j, k, lo, hi)) return 0;
  const bool marrow = inBox(i, j, k, {lo[0] + 2, lo[1] + 2, lo[2] + 2}, {hi[0] - 2, hi[1] - 2, hi[2] - 2});
  return marrow ? kMarrow : kCortex;
}

int64_t count(const LabelImage& labels, uint8_t value) {
  return std::count(labels.voxels.begin(), labels.voxels.end(), value);
}

BoneSeeds seedAt(const std::string& name, const Vec3& p) {
  BoneSeeds b;
  b.name = name;
  b.points_lps_mm.push_back(p);
  return b;
}

SegmentationParams watershedParams() {
  SegmentationParams p;
  p.method = SegmentationMethod::Watershed;
  p.smoothing.iterations = 0;
  p.restrict_to_body = false;
  p.thresholds = ThresholdMode::Fixed;
  return p;
}

TEST(FilledBoneMask, TheMarrowACortexEnclosesIsBoneHoweverDim) {
  const CtVolume ct = test::makeCt({30, 30, 30}, [](int64_t i, int64_t j, int64_t k) {
    const int bone = hollowBox(i, j, k, {5, 5, 5}, {24, 24, 24});
    return bone ? bone : kSoft;
  });
  const FilledMask mask = filledBoneMask(ct, nullptr, {500, 3.0, 270});
  EXPECT_EQ(mask.above_threshold, 20 * 20 * 20 - 16 * 16 * 16);
  EXPECT_EQ(mask.filled, 16 * 16 * 16);
  EXPECT_EQ(mask.inside.at(15, 15, 15), 1);
  EXPECT_EQ(mask.inside.at(3, 15, 15), 0);
}

TEST(FilledBoneMask, AHoleOnlyAClosingEnclosesIsFilledOnlyWhenBrightLikeBone) {
  // An axial ring broken by a 2-voxel gap, around a dim interior (trabecular
  // bone at 300 HU) or around soft tissue (a canal); the ring runs through every slice
  // and is open at both ends, so nothing but the closing encloses the interior.
  for (const int interior : {300, kSoft}) {
    const CtVolume ct = test::makeCt({30, 30, 6}, [&](int64_t i, int64_t j, int64_t) {
      const double r = test::distance2d(static_cast<double>(i), static_cast<double>(j), 15, 15);
      if (r >= 8 && r < 10 && !(i >= 14 && i <= 15 && j > 15)) return kCortex;
      return r < 8 ? interior : kSoft;
    });
    const FilledMask mask = filledBoneMask(ct, nullptr, {500, 3.0, (kSoft + 500) / 2});
    EXPECT_EQ(mask.inside.at(15, 15, 3), interior == 300 ? 1 : 0) << "interior " << interior << " HU";
  }
}

TEST(BoneStructures, TwoThickPartsJoinedByAThinBridgeAreTwoAndABarNarrowingGentlyIsOne) {
  // Two 12 mm cubes joined by a 2 × 2 mm bridge, and a bar narrowing from 12 to 9 mm.
  Volume<uint8_t> joined(VolumeGeometry{{40, 16, 16}, {1, 1, 1}, {0, 0, 0}, kIdentity3}, 0);
  Volume<uint8_t> bar = joined;
  for (int64_t k = 0; k < 16; ++k)
    for (int64_t j = 0; j < 16; ++j)
      for (int64_t i = 0; i < 40; ++i) {
        const bool cube = inBox(i, j, k, {2, 2, 2}, {13, 13, 13}) || inBox(i, j, k, {26, 2, 2}, {37, 13, 13});
        const bool bridge = inBox(i, j, k, {14, 7, 7}, {25, 8, 8});
        joined.at(i, j, k) = cube || bridge;
        const int64_t half = 6 - (i * 2) / 39;  // 6 voxels at one end, 4 at the other
        bar.at(i, j, k) = i >= 2 && i <= 37 && std::abs(j - 8) < half && std::abs(k - 8) < half;
      }
  EXPECT_EQ(boneStructures(joined, {0.6}).count, 2u);
  EXPECT_EQ(boneStructures(bar, {0.6}).count, 1u);
  EXPECT_EQ(boneStructures(joined, {0.0}).count, 1u) << "ratio 0: every connected piece is one bone";
}

TEST(WorkingGrid, ACoarseScanIsInterpolatedOntoAGridOfAtMostTheWorkingSpacing) {
  VolumeGeometry g;
  g.size = {5, 5, 4};
  g.spacing_mm = {4.0, 5.08, 2.5};
  EXPECT_EQ(workingGridFactor(g, 2.0), (Index3{2, 2, 1}));
  EXPECT_EQ(workingGridFactor(g, 0.0), (Index3{1, 1, 1}));
  g.spacing_mm = {0.8, 0.8, 1.0};
  EXPECT_EQ(workingGridFactor(g, 2.0), (Index3{1, 1, 1}));
  // With an odd factor the middle fine voxel lies on the coarse centre and keeps its value.
  const CtVolume ct =
      test::makeCt({5, 5, 5}, [](int64_t i, int64_t j, int64_t k) { return int(i * 100 + j * 10 + k); });
  const CtVolume fine = upsampled(ct, {3, 3, 3});
  EXPECT_EQ(fine.geometry.size, (Index3{15, 15, 15}));
  for (int64_t k = 0; k < 5; ++k)
    for (int64_t j = 0; j < 5; ++j)
      for (int64_t i = 0; i < 5; ++i) EXPECT_EQ(fine.at(3 * i + 1, 3 * j + 1, 3 * k + 1), ct.at(i, j, k));
  const Vec3 centre = fine.geometry.indexToLps({4, 4, 4});
  const Vec3 coarse_centre = ct.geometry.indexToLps({1, 1, 1});
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(centre[a], coarse_centre[a], 1e-9);
}

// Two hollow bones touching face to face through a thin bridge of bright
// partial volume, each seeded in its dim marrow.
CtVolume touchingHollowBones() {
  return test::makeCt({48, 24, 24}, [](int64_t i, int64_t j, int64_t k) {
    if (int b = hollowBox(i, j, k, {2, 2, 2}, {21, 21, 21})) return b;
    if (int b = hollowBox(i, j, k, {26, 2, 2}, {45, 21, 21})) return b;
    if (inBox(i, j, k, {22, 10, 10}, {25, 12, 12})) return 900;  // a thin bright contact
    return kSoft;
  });
}

// The two touching hollow bones segmented from `seeds` by the 3D method.
Expected<SegmentationResult> segmentTouching(const std::vector<BoneSeeds>& seeds) {
  const SegmentationParams params = watershedParams();
  auto prepared = prepareCt(touchingHollowBones(), params);
  if (!prepared) return prepared.error();
  return segmentFromSeeds(*prepared, seeds, params);
}

TEST(WatershedSegmentation, SeedsInDimMarrowGiveEachBoneItsOwnFilledLabel) {
  auto result = segmentTouching({seedAt("left", {12, 12, 12}), seedAt("right", {36, 12, 12})});
  ASSERT_TRUE(result.ok()) << result.error().message;
  EXPECT_TRUE(result->failed_bones.empty());
  const LabelImage& out = result->labels.image;
  EXPECT_EQ(out.at(12, 12, 12), 1) << "the seed lies in its bone";
  EXPECT_EQ(out.at(36, 12, 12), 2);
  // Each bone whole and filled (20³ voxels), the other's never taken; the bridge shared.
  for (uint8_t label : {uint8_t{1}, uint8_t{2}}) {
    EXPECT_GE(count(out, label), 20 * 20 * 20) << int(label);
    EXPECT_LE(count(out, label), 20 * 20 * 20 + 4 * 3 * 3) << int(label);
  }
  for (int64_t k = 2; k <= 21; ++k)
    for (int64_t j = 2; j <= 21; ++j) {
      for (int64_t i = 2; i <= 21; ++i) ASSERT_EQ(out.at(i, j, k), 1);
      for (int64_t i = 26; i <= 45; ++i) ASSERT_EQ(out.at(i, j, k), 2);
    }
}

TEST(WatershedSegmentation, OneSeedAloneTakesItsBoneAndNotTheBoneItTouches) {
  auto result = segmentTouching({seedAt("left", {12, 12, 12})});
  ASSERT_TRUE(result.ok()) << result.error().message;
  const LabelImage& out = result->labels.image;
  EXPECT_GE(count(out, 1), 20 * 20 * 20);
  EXPECT_LE(count(out, 1), 20 * 20 * 20 + 4 * 3 * 3);
  EXPECT_EQ(out.at(36, 12, 12), 0);
}

TEST(WatershedSegmentation, ABoneLeftWithASliverOfItsStructureIsNamedInAWarning) {
  // Two bones seeded in one hollow box: "corner" on its cortex at a corner gets
  // what is nearer it than the centre, about 7 % of the box, against the half its
  // structure holds for it.
  auto result = segmentTouching({seedAt("centre", {12, 12, 12}), seedAt("corner", {2, 2, 2})});
  ASSERT_TRUE(result.ok()) << result.error().message;
  auto warned = [&](const std::string& bone) {
    return std::any_of(result->warnings.begin(), result->warnings.end(),
                       [&](const std::string& w) { return w.find("'" + bone + "' is small") != std::string::npos; });
  };
  EXPECT_TRUE(warned("corner"));
  EXPECT_FALSE(warned("centre"));
  EXPECT_GT(count(result->labels.image, 2), 0) << "it is written, with the warning";
}

TEST(WatershedSegmentation, ASeedOffBoneFailsItsBoneByNameAndTheOthersAreWritten) {
  // "air" lies in soft tissue far from any bone.
  auto result = segmentTouching({seedAt("left", {12, 12, 12}), seedAt("air", {47, 23, 23})});
  ASSERT_TRUE(result.ok()) << result.error().message;
  ASSERT_EQ(result->failed_bones, std::vector<std::string>{"air"});
  EXPECT_GE(count(result->labels.image, 1), 20 * 20 * 20);
  EXPECT_EQ(count(result->labels.image, 2), 0);
  const bool named = std::any_of(result->warnings.begin(), result->warnings.end(),
                                 [](const std::string& w) { return w.find("'air' FAILED") != std::string::npos; });
  EXPECT_TRUE(named);
  // Every seed failing is an error, not an empty file.
  EXPECT_FALSE(segmentTouching({seedAt("air", {47, 23, 23})}).ok());
}

}  // namespace
}  // namespace osteon::segmentation
