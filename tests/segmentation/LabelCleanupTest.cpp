#include "segmentation/LabelCleanup.h"

#include <gtest/gtest.h>

namespace osteon::segmentation {
namespace {

RegionVolume emptyVolume() {
  VolumeGeometry g;
  g.size = {12, 12, 12};
  return RegionVolume(g);
}

TEST(LabelCleanup, KeepsTheLargestPieceOfEachBone) {
  RegionVolume v = emptyVolume();
  for (int64_t k = 1; k <= 4; ++k)
    for (int64_t j = 1; j <= 4; ++j)
      for (int64_t i = 1; i <= 4; ++i) v.at(i, j, k) = 1;
  v.at(8, 8, 8) = 1;  // a stray piece of bone 1
  v.at(5, 5, 5) = 1;  // touches the cube only at a corner: not 6-connected
  v.at(8, 2, 2) = 2;  // bone 2, a single voxel, stays
  const CleanupReport r = keepLargestPieceAndFillCavities(v);
  EXPECT_EQ(r.fragment_voxels_removed, 2);
  EXPECT_EQ(v.at(8, 8, 8), 0);
  EXPECT_EQ(v.at(5, 5, 5), 0);
  EXPECT_EQ(v.at(2, 2, 2), 1);
  EXPECT_EQ(v.at(8, 2, 2), 2);
}

TEST(LabelCleanup, FillsEnclosedCavitiesButNotOpenOnes) {
  RegionVolume v = emptyVolume();
  for (int64_t k = 2; k <= 8; ++k)
    for (int64_t j = 2; j <= 8; ++j)
      for (int64_t i = 2; i <= 8; ++i) {
        const bool shell = i == 2 || i == 8 || j == 2 || j == 8 || k == 2 || k == 8;
        v.at(i, j, k) = shell ? 1 : 0;
      }
  v.at(5, 5, 5) = 2;  // another bone inside the cavity keeps its voxel
  RegionVolume open = v;
  open.at(8, 5, 5) = 0;  // a hole through the shell: the inside is not a cavity
  const CleanupReport closed_report = keepLargestPieceAndFillCavities(v);
  EXPECT_EQ(closed_report.cavity_voxels_filled, 5 * 5 * 5 - 1);
  EXPECT_EQ(v.at(4, 4, 4), 1);
  EXPECT_EQ(v.at(5, 5, 5), 2);
  const CleanupReport open_report = keepLargestPieceAndFillCavities(open);
  EXPECT_EQ(open_report.cavity_voxels_filled, 0);
  EXPECT_EQ(open.at(4, 4, 4), 0);
}

TEST(LabelCleanup, APieceHoldingOneOfTheBonesSeedsIsKeptBesideTheLargest) {
  RegionVolume v = emptyVolume();
  for (int64_t k = 1; k <= 4; ++k)
    for (int64_t j = 1; j <= 4; ++j)
      for (int64_t i = 1; i <= 4; ++i) v.at(i, j, k) = 1;
  v.at(8, 8, 8) = v.at(9, 8, 8) = 1;  // a second piece, where the user seeded bone 1 too
  v.at(8, 2, 8) = 1;                  // a stray piece without a seed
  std::vector<std::vector<int64_t>> seeds(2);
  seeds[1] = {v.geometry.offset(2, 2, 2), v.geometry.offset(9, 8, 8)};
  const CleanupReport r = keepLargestPieceAndFillCavities(v, seeds);
  EXPECT_EQ(r.fragment_voxels_removed, 1);
  EXPECT_EQ(v.at(8, 8, 8), 1);
  EXPECT_EQ(v.at(9, 8, 8), 1);
  EXPECT_EQ(v.at(8, 2, 8), 0);
  EXPECT_EQ(v.at(2, 2, 2), 1);
}

}  // namespace
}  // namespace osteon::segmentation
