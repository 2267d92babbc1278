#include "segmentation/ContourFilling.h"

#include <gtest/gtest.h>

#include <functional>

#include "SyntheticCt.h"

namespace osteon::segmentation {
namespace {

using test::distance2d;
using test::makeCt;

// A bone of cortex between radius 5 and 8 with a marrow hole, in 3 slices.
CtVolume boneWithHole() {
  return makeCt({24, 24, 3}, [](int64_t i, int64_t j, int64_t) {
    const double r = distance2d(i, j, 12, 12);
    return r >= 5 && r <= 8 ? 1200 : r < 5 ? 20 : -50;
  });
}

RegionVolume thresholded(const CtVolume& ct, RegionId id) {
  RegionVolume regions(ct.geometry);
  for (size_t v = 0; v < ct.voxels.size(); ++v) regions.voxels[v] = ct.voxels[v] >= 500 ? id : 0;
  return regions;
}

class FillBothMethods : public testing::TestWithParam<ContourMethod> {};

TEST_P(FillBothMethods, BoneWithAHoleIsFilled) {
  const CtVolume ct = boneWithHole();
  const RegionVolume filled = fillExternalContours(thresholded(ct, 3), ct, {GetParam(), 500});
  for (int64_t k = 0; k < 3; ++k)
    for (int64_t j = 0; j < 24; ++j)
      for (int64_t i = 0; i < 24; ++i)
        EXPECT_EQ(filled.at(i, j, k), distance2d(i, j, 12, 12) <= 8 ? 3 : 0) << i << "," << j << "," << k;
}

TEST_P(FillBothMethods, AnotherBoneInsideTheHoleKeepsItsPixels) {
  CtVolume ct = boneWithHole();
  RegionVolume regions = thresholded(ct, 1);
  for (int64_t k = 0; k < 3; ++k) {
    ct.at(12, 12, k) = 1000;
    regions.at(12, 12, k) = 2;
  }
  const RegionVolume filled = fillExternalContours(regions, ct, {GetParam(), 500});
  EXPECT_EQ(filled.at(12, 12, 1), 2);
  EXPECT_EQ(filled.at(12, 10, 1), 1);  // hole around the other bone: filled
  EXPECT_EQ(filled.at(12, 4, 1), 1);   // cortex
}

INSTANTIATE_TEST_SUITE_P(Filling, FillBothMethods,
                         testing::Values(ContourMethod::MarchingSquares, ContourMethod::EdgeTracking),
                         [](const testing::TestParamInfo<ContourMethod>& param) {
                           return std::string(param.param == ContourMethod::MarchingSquares ? "MarchingSquares"
                                                                                            : "EdgeTracking");
                         });

// A vertebra, in a slice: a body (trabecular, 300 HU) inside a rim
// (600 HU) broken by two 3-pixel gaps, and behind it an arch (600 HU) around the
// spinal canal (cord, 30 HU), the arch also broken by a 3-pixel gap.
CtVolume brokenVertebra() {
  return makeCt({40, 44, 2}, [](int64_t i, int64_t j, int64_t) {
    const double body = distance2d(i, j, 20, 12), canal = distance2d(i, j, 20, 30);
    if (body <= 6) return 300;
    if (body <= 8) return (std::abs(i - 20) <= 1 && j < 12) || (i > 26 && std::abs(j - 12) <= 1) ? 300 : 600;
    if (canal <= 5) return 30;
    if (canal <= 7) return j > 34 && std::abs(i - 20) <= 1 ? 30 : 600;
    return -50;
  });
}

TEST(FillBrokenCortex, ARingWithGapsIsFilledTheCanalInsideAnArchIsNot) {
  const CtVolume ct = brokenVertebra();
  const RegionVolume regions = thresholded(ct, 1);
  FillOptions options{ContourMethod::MarchingSquares, 500};
  // Without closing, the broken rings enclose nothing.
  const RegionVolume plain = fillExternalContours(regions, ct, options);
  EXPECT_EQ(plain.at(20, 12, 0), 0);
  options.close_gaps_px = 2;
  options.min_hole_hu = 0.5f * (40 + 500);  // halfway between soft tissue and the bone threshold
  const RegionVolume closed = fillExternalContours(regions, ct, options);
  for (int64_t k = 0; k < 2; ++k) {
    EXPECT_EQ(closed.at(20, 12, k), 1) << "the body's centre";
    EXPECT_EQ(closed.at(17, 10, k), 1);
    EXPECT_EQ(closed.at(20, 5, k), 1) << "the gap in the rim";
    EXPECT_EQ(closed.at(20, 30, k), 0) << "the canal";
    EXPECT_EQ(closed.at(22, 28, k), 0);
    EXPECT_EQ(closed.at(2, 2, k), 0);
  }
}

// A bone (claimed, 600 HU) in three slices. In the middle slice two creases
// run from its centre out through the cortex, 2 pixels wide, unclaimed: one of
// trabecular bone (260 HU) that is bone in the slices on both sides (a crease
// that opens onto the canal), one a vessel (350 HU) running through all three
// slices (a groove).
TEST(FillBrokenCortex, ACreaseInsideTheBoneIsFilledAGrooveAlongItIsNot) {
  auto crease = [](int64_t i, int64_t j) { return (i == 14 || i == 15) && j >= 15; };
  auto groove = [](int64_t i, int64_t j) { return (j == 14 || j == 15) && i >= 16; };
  const CtVolume ct = makeCt({30, 30, 3}, [&](int64_t i, int64_t j, int64_t k) {
    if (distance2d(i, j, 15, 15) > 8) return -50;
    if (groove(i, j)) return 350;
    return k == 1 && crease(i, j) ? 260 : 600;
  });
  const RegionVolume regions = thresholded(ct, 1);
  FillOptions options{ContourMethod::MarchingSquares, 500};
  options.close_gaps_px = 2;
  options.min_hole_hu = 150;
  options.min_crease_hu = 200;
  const RegionVolume filled = fillExternalContours(regions, ct, options);
  for (int64_t j = 16; j <= 22; ++j) EXPECT_EQ(filled.at(14, j, 1), 1) << "the crease at " << j;
  for (int64_t i = 17; i <= 22; ++i) EXPECT_EQ(filled.at(i, 14, 1), 0) << "the groove at " << i;
}

// One slice of `size` × `size` pixels: a rim (600 HU) from radius `inner` to
// `outer` round a trabecular body (300 HU) at the centre.
CtVolume rimAroundBody(int64_t size, double inner, double outer) {
  return makeCt({size, size, 1}, [=](int64_t i, int64_t j, int64_t) {
    const double r = distance2d(i, j, size / 2, size / 2);
    return r >= inner && r <= outer ? 600 : r < inner ? 300 : -50;
  });
}

// The rim is bone 2's except where `taken(i, j)`: there it is the neighbour's, bone 1.
RegionVolume rimTakenWhere(const CtVolume& ct, const std::function<bool(int64_t, int64_t)>& taken) {
  RegionVolume regions = thresholded(ct, 2);
  for (int64_t j = 0; j < ct.geometry.size[1]; ++j)
    for (int64_t i = 0; i < ct.geometry.size[0]; ++i)
      if (taken(i, j) && regions.at(i, j, 0) == 2) regions.at(i, j, 0) = 1;
  return regions;
}

RegionVolume fillClosingGaps(const RegionVolume& regions, const CtVolume& ct) {
  FillOptions options{ContourMethod::MarchingSquares, 500};
  options.close_gaps_px = 2;
  options.min_hole_hu = 150;
  return fillExternalContours(regions, ct, options);
}

// A vertebral body at 3 mm: a rim (bone 2) round a trabecular interior, with a
// 7-pixel stretch of the rim taken by the neighbour across the disc (bone 1):
// too wide for the closing, but another bone's pixels wall the body in too, and
// the body goes to the bone whose rim walls it.
TEST(FillBrokenCortex, ARimPartlyTakenByANeighbourStillEnclosesItsBody) {
  const CtVolume ct = rimAroundBody(30, 5, 8);
  const RegionVolume filled =
      fillClosingGaps(rimTakenWhere(ct, [](int64_t i, int64_t j) { return j < 15 && i >= 12 && i <= 18; }), ct);
  EXPECT_EQ(filled.at(15, 15, 0), 2) << "the body's centre";
  EXPECT_EQ(filled.at(13, 16, 0), 2);
  EXPECT_EQ(filled.at(15, 8, 0), 1) << "the neighbour keeps its pixels";
  EXPECT_EQ(filled.at(2, 2, 0), 0);
}

// The neighbour took the rim's whole left third, so the bone's own pixels (and
// its box) start right of where its body does: the body must still be filled,
// walled in by both bones, not opened onto the outside by the box's edge.
TEST(FillBrokenCortex, ABodyWalledPartlyByANeighbourBeyondTheBonesOwnBoxIsFilled) {
  const CtVolume ct = rimAroundBody(40, 8, 11);
  const RegionVolume filled = fillClosingGaps(rimTakenWhere(ct, [](int64_t i, int64_t) { return i <= 16; }), ct);
  EXPECT_EQ(filled.at(20, 20, 0), 2) << "the body's centre";
  EXPECT_EQ(filled.at(13, 20, 0), 2) << "the body left of the bone's own pixels";
  EXPECT_EQ(filled.at(10, 20, 0), 1) << "the neighbour keeps its pixels";
  EXPECT_EQ(filled.at(2, 2, 0), 0);
}

// A shaft (cortex 600 HU, radius 9–11, trabecular bone inside at 300 HU) whose
// cortex has a gap 7 pixels wide in slices 4–6, too wide for the closing: those
// slices are left open, but across the other two axes the cortex is whole.
TEST(FillBrokenCortex, ASliceOpenedByAWideGapIsFilledAcrossTheOtherAxes) {
  auto gap = [](int64_t i, int64_t j, int64_t k) { return k >= 4 && k <= 6 && i >= 20 && j >= 17 && j <= 23; };
  const CtVolume ct = makeCt({40, 40, 11}, [&](int64_t i, int64_t j, int64_t k) {
    const double r = distance2d(i, j, 20, 20);
    if (r >= 9 && r <= 11) return gap(i, j, k) ? 40 : 600;
    return r < 9 ? 300 : -50;
  });
  FillOptions options{ContourMethod::MarchingSquares, 500};
  options.close_gaps_px = 2;
  options.min_hole_hu = 150;
  RegionVolume filled = fillExternalContours(thresholded(ct, 1), ct, options);
  ASSERT_EQ(filled.at(15, 14, 5), 0) << "the gap opens the slice";
  ASSERT_EQ(filled.at(15, 14, 2), 1);
  EXPECT_GT(fillAcrossOtherAxes(filled, ct, options.min_hole_hu), 0);
  for (int64_t k = 4; k <= 6; ++k) {
    EXPECT_EQ(filled.at(15, 14, k), 1) << k;
    EXPECT_EQ(filled.at(15, 26, k), 1) << k;
    EXPECT_EQ(filled.at(2, 2, k), 0) << k;
    EXPECT_EQ(filled.at(22, 20, k), 0) << "the gap itself reads 40 HU";
  }
}

TEST(FillPolygon, FillsPixelCentresInside) {
  Contour square;
  square.points = {{0.5, 0.5}, {3.5, 0.5}, {3.5, 2.5}, {0.5, 2.5}};
  square.min = {0.5, 0.5};
  square.max = {3.5, 2.5};
  std::vector<RegionId> fill(5 * 4, 0);
  fillPolygon(square, 5, 4, 9, fill.data());
  for (int64_t y = 0; y < 4; ++y)
    for (int64_t x = 0; x < 5; ++x)
      EXPECT_EQ(fill[static_cast<size_t>(y * 5 + x)], (x >= 1 && x <= 3 && y >= 1 && y <= 2) ? 9 : 0) << x << "," << y;
}

}  // namespace
}  // namespace osteon::segmentation
