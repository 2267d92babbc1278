#include "segmentation/ScanThresholds.h"

#include <gtest/gtest.h>

#include "SyntheticCt.h"

namespace osteon::segmentation {
namespace {

using test::distance2d;
using test::makeCt;

// A body of soft tissue (40 HU, with a ±6 HU ripple so the peak has a width), fat
// around it (−100 HU, more of it than soft tissue), and a bone disc at `bone_hu`.
CtVolume bodyWithBone(int bone_hu) {
  return makeCt({60, 60, 4}, [bone_hu](int64_t i, int64_t j, int64_t k) {
    const double r = distance2d(i, j, 30, 30);
    if (r <= 6) return bone_hu;
    if (r <= 16) return 40 + static_cast<int>((i + 2 * j + 3 * k) % 13) - 6;
    if (r <= 28) return -100;
    return -1000;
  });
}

TEST(ScanThresholds, HalfWayBetweenSoftTissueAndTheBoneTheScanShows) {
  for (int bone : {250, 1400}) {
    const auto t = estimateThresholds(bodyWithBone(bone), nullptr);
    ASSERT_TRUE(t.has_value()) << bone;
    EXPECT_NEAR(t->soft_tissue_hu, 40, 6) << "the soft-tissue peak, not the larger fat peak";
    EXPECT_EQ(t->bright_bone_hu, bone);
    EXPECT_NEAR(t->bone_lower_hu, (40 + bone) / 2, 4) << bone;
    EXPECT_GE(t->cortical_lower_hu, t->bone_lower_hu);
    EXPECT_LT(t->cortical_lower_hu, bone);
    EXPECT_NE(t->describe().find("bone from"), std::string::npos);
  }
}

TEST(ScanThresholds, NothingWhenTheScanShowsNoBone) {
  EXPECT_FALSE(estimateThresholds(bodyWithBone(40), nullptr).has_value());
  const CtVolume air = makeCt({10, 10, 2}, [](int64_t, int64_t, int64_t) { return -1000; });
  EXPECT_FALSE(estimateThresholds(air, nullptr).has_value());
}

}  // namespace
}  // namespace osteon::segmentation
