#include "segmentation/NearBrightBone.h"

#include <gtest/gtest.h>

#include "SyntheticCt.h"

namespace osteon::segmentation {
namespace {

using test::makeCt;

// A rib at 3 mm (x < 10: its cortex 250 HU) and its costal cartilage beyond it
// (x >= 10: 120 HU, above a scan's low bone threshold), 1 mm voxels.
TEST(NearBrightBone, TheRibIsNearBrightBoneItsCartilageBeyondReachIsNot) {
  const CtVolume ct = makeCt({40, 5, 5}, [](int64_t i, int64_t, int64_t) { return i < 10 ? 250 : 120; });
  const Volume<uint8_t> near = nearBrightBone(ct, 191, 6.0, nullptr);
  EXPECT_EQ(near.at(0, 2, 2), 1);
  EXPECT_EQ(near.at(9, 2, 2), 1);
  EXPECT_EQ(near.at(15, 2, 2), 1) << "6 mm from the rib's end";
  EXPECT_EQ(near.at(16, 2, 2), 0);
  EXPECT_EQ(near.at(39, 2, 2), 0);
}

TEST(NearBrightBone, OnlyWithinTheGivenMask) {
  const CtVolume ct = makeCt({20, 3, 3}, [](int64_t i, int64_t, int64_t) { return i == 5 ? 400 : 40; });
  Volume<uint8_t> body(ct.geometry, 1);
  body.at(6, 1, 1) = 0;
  const Volume<uint8_t> near = nearBrightBone(ct, 191, 3.0, &body);
  EXPECT_EQ(near.at(5, 1, 1), 1);
  EXPECT_EQ(near.at(6, 1, 1), 0);
  EXPECT_EQ(near.at(7, 1, 1), 1);
  EXPECT_EQ(near.at(9, 1, 1), 0);
}

}  // namespace
}  // namespace osteon::segmentation
