#include "segmentation/SeedPropagation.h"

#include <gtest/gtest.h>

#include "SyntheticCt.h"

namespace osteon::segmentation {
namespace {

using test::distance2d;
using test::makeCt;

// A bone (disc of radius 2) whose centre moves `shift` pixels along i per slice.
CtVolume slantedRod(int shift) {
  return makeCt({60, 12, 8}, [shift](int64_t i, int64_t j, int64_t k) {
    return distance2d(i, j, 5.0 + shift * k, 6) <= 2 ? 1000 : 0;
  });
}

int64_t slicesReached(const RegionVolume& claim, RegionId id) {
  int64_t slices = 0;
  for (int64_t k = 0; k < claim.geometry.size[2]; ++k) {
    bool any = false;
    for (int64_t j = 0; j < claim.geometry.size[1]; ++j)
      for (int64_t i = 0; i < claim.geometry.size[0]; ++i) any = any || claim.at(i, j, k) == id;
    slices += any;
  }
  return slices;
}

TEST(SeedPropagation, OneSeedGrowsTheBoneThroughEverySlice) {
  const CtVolume ct = slantedRod(1);
  GrowthDomain domain{&ct, nullptr, {500, 3071}, 3};
  RegionVolume claim(ct.geometry);
  const PropagationResult r = propagateSeeds(domain, claim, {ct.geometry.offset(5, 6, 0)}, 1);
  EXPECT_EQ(r.regions, 8);
  EXPECT_EQ(slicesReached(claim, 1), 8);
  int64_t rod_voxels = 0;
  for (int16_t v : ct.voxels) rod_voxels += v > 0;
  EXPECT_EQ(r.voxels, rod_voxels);
  EXPECT_TRUE(r.seeds_met.empty());
}

TEST(SeedPropagation, WindowSizeDecidesHowFarANeighbouringSliceIsSearched) {
  // The disc jumps 6 pixels per slice, so its edges are 2 pixels apart from one
  // slice to the next: a 3×3 window (reach 1) misses, a 5×5 one (reach 2) finds it.
  const CtVolume ct = slantedRod(6);
  RegionVolume narrow(ct.geometry), wide(ct.geometry);
  propagateSeeds({&ct, nullptr, {500, 3071}, 3}, narrow, {ct.geometry.offset(5, 6, 0)}, 1);
  propagateSeeds({&ct, nullptr, {500, 3071}, 5}, wide, {ct.geometry.offset(5, 6, 0)}, 1);
  EXPECT_EQ(slicesReached(narrow, 1), 1);
  EXPECT_EQ(slicesReached(wide, 1), 8);
}

TEST(SeedPropagation, ReportsASeedAnotherBoneAlreadyReached) {
  const CtVolume ct = slantedRod(1);
  GrowthDomain domain{&ct, nullptr, {500, 3071}, 3};
  RegionVolume claim(ct.geometry);
  propagateSeeds(domain, claim, {ct.geometry.offset(5, 6, 0)}, 1);
  const PropagationResult second = propagateSeeds(domain, claim, {ct.geometry.offset(12, 6, 7)}, 2);
  EXPECT_EQ(second.voxels, 0);
  ASSERT_EQ(second.seeds_met.size(), 1u);
  EXPECT_EQ(second.seeds_met[0], 1);
}

}  // namespace
}  // namespace osteon::segmentation
