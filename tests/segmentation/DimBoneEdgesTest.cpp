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
      if (distance2d(i, j, 15, 15) <= 8) EXPECT_EQ(claim.at(i, j, 1), 1) << i << "," << j;
}

}  // namespace
}  // namespace osteon::segmentation
