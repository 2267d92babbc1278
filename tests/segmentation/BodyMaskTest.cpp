#include "segmentation/BodyMask.h"

#include <gtest/gtest.h>

#include "SyntheticCt.h"

namespace osteon::segmentation {
namespace {

using test::distance2d;
using test::makeCt;

TEST(BodyMask, TheBodyWithItsLungsButNotTheTable) {
  // Body: disc of radius 12 at 40 HU with an air-filled "lung" of radius 4
  // inside; a table strip at 300 HU below it, separated by air.
  const CtVolume ct = makeCt({40, 40, 2}, [](int64_t i, int64_t j, int64_t) {
    if (distance2d(i, j, 20, 16) <= 4) return -900;
    if (distance2d(i, j, 20, 16) <= 12) return 40;
    if (j >= 33 && j <= 35) return 300;
    return -1000;
  });
  const Volume<uint8_t> body = bodyMask(ct, -300);
  for (int64_t k = 0; k < 2; ++k) {
    EXPECT_EQ(body.at(20, 16, k), 1);  // the lung is inside the body
    EXPECT_EQ(body.at(20, 8, k), 1);
    EXPECT_EQ(body.at(20, 34, k), 0);  // table
    EXPECT_EQ(body.at(2, 2, k), 0);    // air
  }
}

}  // namespace
}  // namespace osteon::segmentation
