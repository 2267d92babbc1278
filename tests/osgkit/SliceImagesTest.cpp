// The studio's slice images: window/level, orientation as radiologists read
// slices, the label overlay's colours and seed markers, checked pixel by pixel.
#include <gtest/gtest.h>

#include <algorithm>

#include "osgkit/SliceImages.h"

namespace osteon::osgkit {
namespace {

// 6 × 5 × 4 voxels of 1 mm; every voxel −1000 HU except the ones a test sets.
CtVolume smallCt() {
  VolumeGeometry g;
  g.size = {6, 5, 4};
  return CtVolume(g, -1000);
}

// The pixel (column, row from the top) of the image, as the view shows it.
const unsigned char* at(const osg::Image& image, int column, int row) {
  return image.data(static_cast<unsigned>(column), static_cast<unsigned>(image.t() - 1 - row));
}

TEST(SliceImages, TheWindowMapsItsEndsToBlackAndWhite) {
  CtVolume ct = smallCt();
  ct.at(0, 0, 2) = -100;  // level − window/2 of the bone preset
  ct.at(1, 0, 2) = 400;   // its level
  ct.at(2, 0, 2) = 900;   // level + window/2
  ct.at(3, 0, 2) = 3000;  // beyond: white
  const auto image = sliceImage(ct, {SliceAxis::Axial, 2}, kBoneWindow);
  ASSERT_EQ(image->s(), 6);
  ASSERT_EQ(image->t(), 5);
  EXPECT_EQ(at(*image, 0, 0)[0], 0);
  EXPECT_EQ(at(*image, 1, 0)[0], 128);
  EXPECT_EQ(at(*image, 2, 0)[0], 255);
  EXPECT_EQ(at(*image, 3, 0)[0], 255);
  EXPECT_EQ(at(*image, 4, 0)[0], 0);  // air
  const auto soft = sliceImage(ct, {SliceAxis::Axial, 2}, kSoftTissueWindow);
  EXPECT_EQ(at(*soft, 0, 0)[0], 38);   // −100 HU: 60/400 of the way up soft tissue's window (−160 … 240)
  EXPECT_EQ(at(*soft, 1, 0)[0], 255);  // 400 HU: white
}

TEST(SliceImages, EachViewShowsTheVoxelWhereARadiologistLooksForIt) {
  CtVolume ct = smallCt();
  ct.at(4, 1, 3) = 2000;  // left (+i), near the front (small j), top slice (k = 3 of 0..3)
  const auto axial = sliceImage(ct, {SliceAxis::Axial, 3}, kBoneWindow);
  EXPECT_EQ(at(*axial, 4, 1)[0], 255);  // on the right, near the top
  const auto coronal = sliceImage(ct, {SliceAxis::Coronal, 1}, kBoneWindow);
  ASSERT_EQ(coronal->t(), 4);
  EXPECT_EQ(at(*coronal, 4, 0)[0], 255);  // superior at the top
  const auto sagittal = sliceImage(ct, {SliceAxis::Sagittal, 4}, kBoneWindow);
  ASSERT_EQ(sagittal->s(), 5);
  EXPECT_EQ(at(*sagittal, 1, 0)[0], 255);  // anterior on the left, superior at the top
  for (SliceAxis axis : {SliceAxis::Axial, SliceAxis::Coronal, SliceAxis::Sagittal}) {
    const auto [column, row] = pixelOfVoxel(ct.geometry, axis, {4, 1, 3});
    const SliceView view = sliceThrough(ct.geometry, axis, ct.geometry.indexToLps({4, 1, 3}));
    EXPECT_EQ(voxelAtPixel(ct.geometry, view, column, row), (Index3{4, 1, 3}));
  }
  EXPECT_EQ(sliceThrough(ct.geometry, SliceAxis::Axial, {0, 0, 99}).index, 3);  // clamped into the volume
}

TEST(SliceImages, LabelsAreBlendedInTheirBonesColoursAndSeedsDrawnInTheirs) {
  CtVolume ct = smallCt();
  LabelledVolume labels{LabelImage(ct.geometry, 0), {}};
  labels.table.labels = {{1, "femur", {1, 0.5, 0}}};
  labels.image.at(2, 2, 1) = 1;
  ct.at(2, 2, 1) = 400;  // grey 128 under it
  const auto image =
      sliceImage(ct, {SliceAxis::Axial, 1}, kBoneWindow, {&labels, 0.4},
                 {{ct.geometry.indexToLps({5, 4, 1}), {0, 1, 0}}, {ct.geometry.indexToLps({0, 0, 2}), {0, 0, 1}}}, 1);
  const unsigned char* bone = at(*image, 2, 2);
  EXPECT_EQ(bone[0], 179);  // 0.6 · 128 + 0.4 · 255 · 1
  EXPECT_EQ(bone[1], 128);  // 0.6 · 128 + 0.4 · 255 · 0.5
  EXPECT_EQ(bone[2], 77);   // 0.6 · 128
  const unsigned char* seed = at(*image, 5, 4);
  EXPECT_EQ(seed[0], 0);
  EXPECT_EQ(seed[1], 255);
  EXPECT_EQ(at(*image, 4, 4)[1], 255);  // the marker's disc, radius 1
  EXPECT_EQ(at(*image, 4, 3)[1], 0);    // its corner is not in the disc
  EXPECT_EQ(at(*image, 0, 0)[2], 0);    // the seed in the next slice is not drawn here
}

TEST(SliceImages, DoubtfulVoxelsAreHatchedOverTheLabels) {
  CtVolume ct = smallCt();
  LabelledVolume labels{LabelImage(ct.geometry, 0), {}};
  labels.table.labels = {{1, "femur", {1, 0.5, 0}}};
  labels.image.at(2, 2, 1) = labels.image.at(3, 2, 1) = 1;
  Volume<uint8_t> confidence(ct.geometry, 100);
  confidence.at(2, 2, 1) = confidence.at(3, 2, 1) = confidence.at(4, 4, 1) = 60;
  const auto plain = sliceImage(ct, {SliceAxis::Axial, 1}, kBoneWindow, {&labels, 0.4});
  const auto hatched = sliceImage(ct, {SliceAxis::Axial, 1}, kBoneWindow, {&labels, 0.4, &confidence});
  auto same = [&](int column, int row) {
    return std::equal(at(*plain, column, row), at(*plain, column, row) + 3, at(*hatched, column, row));
  };
  auto magenta = [&](int column, int row) {
    const unsigned char* p = at(*hatched, column, row);
    return p[0] == 255 && p[1] == 0 && p[2] == 255;
  };
  // Every other doubtful pixel (column + row even) in the doubt colour, the rest as they were.
  EXPECT_EQ(magenta(2, 2) + magenta(3, 2), 1);
  EXPECT_EQ(same(2, 2) + same(3, 2), 1);
  EXPECT_TRUE(magenta(4, 4));
  for (int row = 0; row < 5; ++row)
    for (int column = 0; column < 6; ++column)
      if (!(row == 2 && (column == 2 || column == 3)) && !(row == 4 && column == 4)) {
        EXPECT_TRUE(same(column, row)) << column << "," << row;
      }
}

}  // namespace
}  // namespace osteon::osgkit
