#include "segmentation/SeedSearch.h"

#include <gtest/gtest.h>

#include "SyntheticCt.h"

namespace osteon::segmentation {
namespace {

using test::distance2d;
using test::makeCt;

// Slice 1 holds two cortical discs (radius 5 and 3) and a one-pixel speck.
CtVolume twoDiscsAndASpeck() {
  return makeCt({40, 30, 3}, [](int64_t i, int64_t j, int64_t k) {
    if (k != 1) return 0;
    if (distance2d(i, j, 10, 10) <= 5) return 1200;
    if (distance2d(i, j, 30, 20) <= 3) return 900;
    if (i == 30 && j == 5) return 1500;
    return 0;
  });
}

TEST(SeedSearch, OneSeedPerRegionAndSmallRegionsDropped) {
  const CtVolume ct = twoDiscsAndASpeck();
  SegmentationParams params;
  params.cortical_hu = {700, 3071};
  params.seed_min_area_mm2 = 4.0;
  std::vector<uint8_t> kept(40 * 30, 0);
  const std::vector<CandidateSeed> seeds = findSeedsInSlice(ct, nullptr, 1, params, kept.data());
  ASSERT_EQ(seeds.size(), 2u);  // the 1 mm² speck is below 4 mm²
  // Raster order: the first in-range pixel of each disc starts its region.
  EXPECT_EQ(seeds[0].voxel, (Index3{10, 5, 1}));
  EXPECT_EQ(seeds[0].slice, 1);
  EXPECT_EQ(seeds[0].lps_mm, (Vec3{10, 5, 1}));
  EXPECT_DOUBLE_EQ(seeds[0].mean_hu, 1200);
  EXPECT_DOUBLE_EQ(seeds[1].mean_hu, 900);
  int64_t disc_pixels = 0;
  for (int64_t j = 0; j < 30; ++j)
    for (int64_t i = 0; i < 40; ++i) disc_pixels += distance2d(i, j, 10, 10) <= 5;
  EXPECT_DOUBLE_EQ(seeds[0].area_mm2, static_cast<double>(disc_pixels));
  EXPECT_EQ(kept[10 * 40 + 10], 1);  // disc centre is in a kept region
  EXPECT_EQ(kept[5 * 40 + 30], 0);   // the dropped speck is not
  EXPECT_TRUE(findSeedsInSlice(ct, nullptr, 0, params).empty());
}

TEST(SeedSearch, OnlyInsideTheBodyWhenAMaskIsGiven) {
  const CtVolume ct = twoDiscsAndASpeck();
  Volume<uint8_t> body(ct.geometry, 0);
  for (int64_t j = 0; j < 30; ++j)
    for (int64_t i = 0; i < 20; ++i) body.at(i, j, 1) = 1;  // left half only
  SegmentationParams params;
  params.seed_min_area_mm2 = 4.0;
  const std::vector<CandidateSeed> seeds = findSeedsInSlice(ct, &body, 1, params);
  ASSERT_EQ(seeds.size(), 1u);
  EXPECT_DOUBLE_EQ(seeds[0].mean_hu, 1200);
}

}  // namespace
}  // namespace osteon::segmentation
