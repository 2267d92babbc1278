#include <gtest/gtest.h>

#include <cmath>

#include "common/Expected.h"
#include "common/LabelTable.h"
#include "common/Volume.h"

namespace osteon {
namespace {

VolumeGeometry obliqueGeometry() {
  VolumeGeometry g;
  g.size = {4, 5, 6};
  g.spacing_mm = {0.5, 0.75, 2.0};
  g.origin_lps_mm = {-10, 20, 30};
  const double c = std::cos(0.3), s = std::sin(0.3);
  g.direction = {{{c, -s, 0}, {s, c, 0}, {0, 0, 1}}};  // 0.3 rad about z
  return g;
}

TEST(VolumeGeometry, IndexToLpsAppliesSpacingDirectionAndOrigin) {
  const VolumeGeometry g = obliqueGeometry();
  const Vec3 p = g.indexToLps({2, 0, 1});
  // index (2,0,1) → scaled (1, 0, 2) → rotated (cos .3, sin .3, 2) → plus origin
  EXPECT_NEAR(p[0], -10 + std::cos(0.3), 1e-12);
  EXPECT_NEAR(p[1], 20 + std::sin(0.3), 1e-12);
  EXPECT_NEAR(p[2], 32, 1e-12);
}

TEST(VolumeGeometry, LpsToIndexInvertsIndexToLps) {
  const VolumeGeometry g = obliqueGeometry();
  const Vec3 index{1.25, 3.5, 4.75};
  const Vec3 back = g.lpsToIndex(g.indexToLps(index));
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(back[a], index[a], 1e-9);
  EXPECT_EQ(nearestVoxel(g, g.indexToLps({3, 1, 2})), (Index3{3, 1, 2}));
}

TEST(VolumeGeometry, OffsetIsXFastest) {
  VolumeGeometry g;
  g.size = {3, 4, 5};
  EXPECT_EQ(g.offset(1, 0, 0), 1);
  EXPECT_EQ(g.offset(0, 1, 0), 3);
  EXPECT_EQ(g.offset(0, 0, 1), 12);
  EXPECT_EQ(g.voxelCount(), 60);
  EXPECT_TRUE(g.contains({2, 3, 4}));
  EXPECT_FALSE(g.contains({3, 0, 0}));
  EXPECT_FALSE(g.contains({0, -1, 0}));
}

TEST(LabelTable, FindsByValueAndNameAndCountsVoxels) {
  LabelImage image(VolumeGeometry{{2, 2, 2}, {1, 1, 1}, {0, 0, 0}, kIdentity3});
  image.at(0, 0, 0) = 1;
  image.at(1, 1, 1) = 2;
  image.at(1, 0, 1) = 2;
  LabelTable table;
  table.labels = {{1, "femur", {1, 0, 0}}, {2, "tibia", {0, 1, 0}}};
  ASSERT_NE(table.findByName("tibia"), nullptr);
  EXPECT_EQ(table.findByName("tibia")->value, 2);
  EXPECT_EQ(table.findByValue(1)->name, "femur");
  EXPECT_EQ(table.findByValue(3), nullptr);
  const auto counts = countLabels(image);
  EXPECT_EQ(counts[0], 5);
  EXPECT_EQ(counts[1], 1);
  EXPECT_EQ(counts[2], 2);
}

TEST(Expected, CarriesValueOrError) {
  Expected<int> good = 3;
  Expected<int> bad = badInput("x.nrrd: broken");
  ASSERT_TRUE(good);
  EXPECT_EQ(*good, 3);
  ASSERT_FALSE(bad);
  EXPECT_EQ(bad.error().kind, ErrorKind::BadInput);
  EXPECT_EQ(bad.error().message, "x.nrrd: broken");
  Status fine;
  EXPECT_TRUE(fine);
  Status failed = internalError("disk full");
  EXPECT_FALSE(failed);
  EXPECT_EQ(failed.error().kind, ErrorKind::Internal);
}

}  // namespace
}  // namespace osteon
