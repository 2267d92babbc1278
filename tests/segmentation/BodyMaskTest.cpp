#include "segmentation/BodyMask.h"

#include <gtest/gtest.h>

#include "SyntheticCt.h"

namespace osteon::segmentation {
namespace {

using test::distance2d;
using test::makeCt;

TEST(BodyMask, TheBodyWithItsLungsButNotTheTable) {
  // Body: disc of radius 14 at 40 HU with an air-filled "lung" of radius 3
  // inside; a table strip at 300 HU below it, separated by air.
  const CtVolume ct = makeCt({40, 40, 2}, [](int64_t i, int64_t j, int64_t) {
    if (distance2d(i, j, 20, 16) <= 3) return -900;
    if (distance2d(i, j, 20, 16) <= 14) return 40;
    if (j >= 33 && j <= 35) return 300;
    return -1000;
  });
  const Volume<uint8_t> body = bodyMask(ct, BodyMaskOptions{});
  for (int64_t k = 0; k < 2; ++k) {
    EXPECT_EQ(body.at(20, 16, k), 1);  // the lung is inside the body
    EXPECT_EQ(body.at(20, 8, k), 1);
    EXPECT_EQ(body.at(20, 34, k), 0);  // table
    EXPECT_EQ(body.at(2, 2, k), 0);    // air
  }
}

TEST(BodyMask, BothLegsAndAnArmBesideTheTrunkAreBody) {
  // Two legs side by side (radius 14 and 12, apart), a smaller arm (radius 11)
  // beside the larger one, and a table 4 px thick under all of them, as wide as
  // the slice: the table is the largest area, but thin.
  const CtVolume ct = makeCt({100, 60, 1}, [](int64_t i, int64_t j, int64_t) {
    if (distance2d(i, j, 25, 25) <= 14) return 50;
    if (distance2d(i, j, 62, 25) <= 12) return 50;
    if (distance2d(i, j, 88, 25) <= 11) return 50;
    if (j >= 45 && j <= 48) return 400;
    return -1000;
  });
  const Volume<uint8_t> body = bodyMask(ct, BodyMaskOptions{});
  EXPECT_EQ(body.at(25, 25, 0), 1);
  EXPECT_EQ(body.at(62, 25, 0), 1);
  EXPECT_EQ(body.at(88, 25, 0), 1);
  EXPECT_EQ(body.at(44, 25, 0), 0);  // air between the legs
  EXPECT_EQ(body.at(50, 46, 0), 0);  // table
}

TEST(BodyMask, SmallAndThinAreasAreNotBody) {
  // A 2 mm cable (area too small) and a hollow cushion shell 5 px thick whose
  // area is large: neither is body, the disc of radius 10 is.
  const CtVolume ct = makeCt({80, 60, 1}, [](int64_t i, int64_t j, int64_t) {
    if (distance2d(i, j, 20, 20) <= 10) return 40;
    if (distance2d(i, j, 45, 20) <= 1) return 40;
    const double r = distance2d(i, j, 60, 40);
    if (r >= 13 && r <= 17) return -100;
    return -1000;
  });
  BodyMaskOptions options;
  const Volume<uint8_t> body = bodyMask(ct, options);
  EXPECT_EQ(body.at(20, 20, 0), 1);
  EXPECT_EQ(body.at(45, 20, 0), 0);
  EXPECT_EQ(body.at(60, 24, 0), 0);  // on the shell
  EXPECT_EQ(body.at(60, 40, 0), 0);  // inside it
  options.min_thickness_mm = 2;      // a thinner limit keeps the shell, and fills it
  const Volume<uint8_t> thin = bodyMask(ct, options);
  EXPECT_EQ(thin.at(60, 24, 0), 1);
  EXPECT_EQ(thin.at(60, 40, 0), 1);
}

}  // namespace
}  // namespace osteon::segmentation
