#include "common/DistanceTransform.h"

#include <gtest/gtest.h>

#include <cmath>

namespace osteon {
namespace {

TEST(DistanceTransform, ExactEuclideanMillimetresOnAnAnisotropicGrid) {
  // One outside voxel in the middle of an inside block, 0.5 × 1 × 2 mm voxels.
  VolumeGeometry g;
  g.size = {9, 7, 5};
  g.spacing_mm = {0.5, 1.0, 2.0};
  Volume<uint8_t> inside(g, 1);
  inside.at(4, 3, 2) = 0;
  const std::vector<float> d = squaredDistanceToOutside(inside);
  for (int64_t k = 0; k < 5; ++k)
    for (int64_t j = 0; j < 7; ++j)
      for (int64_t i = 0; i < 9; ++i) {
        const double dx = (i - 4) * 0.5, dy = (j - 3) * 1.0, dz = (k - 2) * 2.0;
        EXPECT_NEAR(d[static_cast<size_t>(g.offset(i, j, k))], dx * dx + dy * dy + dz * dz, 1e-4) << i << j << k;
      }
}

TEST(DistanceTransform, BeyondTheVolumeIsInsideBeyondASliceIsOutside) {
  VolumeGeometry g;
  g.size = {6, 1, 1};
  Volume<uint8_t> inside(g, 1);
  inside.at(0, 0, 0) = 0;
  const std::vector<float> volume = squaredDistanceToOutside(inside);
  EXPECT_FLOAT_EQ(volume[5], 25.0f) << "the far end is 5 voxels from the only outside voxel";
  const std::vector<float> slice = squaredDistanceInSlice(inside.voxels.data(), 6, 1, 1.0, 1.0);
  EXPECT_FLOAT_EQ(slice[5], 1.0f) << "the slice's border is one voxel beyond it";
  EXPECT_FLOAT_EQ(slice[2], 1.0f) << "above and below the one-row slice lies its border";
}

}  // namespace
}  // namespace osteon
