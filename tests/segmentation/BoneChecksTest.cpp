#include "segmentation/BoneChecks.h"

#include <gtest/gtest.h>

#include "SyntheticCt.h"

namespace osteon::segmentation {
namespace {

using test::makeCt;

LabelImage labelsOf(const Index3& size, const std::function<uint8_t(int64_t, int64_t, int64_t)>& label) {
  VolumeGeometry g;
  g.size = size;
  LabelImage image(g);
  for (int64_t k = 0; k < size[2]; ++k)
    for (int64_t j = 0; j < size[1]; ++j)
      for (int64_t i = 0; i < size[0]; ++i) image.at(i, j, k) = label(i, j, k);
  return image;
}

LabelTable names() {
  LabelTable t;
  t.labels = {{1, "femur", {1, 0, 0}}, {2, "tibia", {0, 1, 0}}};
  return t;
}

TEST(BoneChecks, AnInnerBoneOfEvenAreaLooksFine) {
  const LabelImage labels = labelsOf({30, 30, 12}, [](int64_t i, int64_t j, int64_t k) {
    return uint8_t(k >= 2 && k <= 9 && i >= 10 && i <= 19 && j >= 10 && j <= 19);
  });
  const CtVolume ct = makeCt({30, 30, 12}, [](int64_t, int64_t, int64_t) { return 1200; });
  const std::vector<BoneChecks> checks = checkBones(labels, ct);
  EXPECT_TRUE(checks[1].flags(names()).empty());
  EXPECT_EQ(checks[1].border_area_mm2, 0);
  EXPECT_EQ(checks[1].leak_slice, -1);
}

TEST(BoneChecks, BorderLeakMetalAndWideContactAreFlagged) {
  // Bone 1: 10×10 per slice, reaching the top face, its area jumping to 20×20 at
  // slice 6 (a leak into a neighbour); bone 2 below it, sharing 10×10 mm of face;
  // a 3071 HU voxel (metal) just below bone 2.
  const LabelImage labels = labelsOf({30, 30, 12}, [](int64_t i, int64_t j, int64_t k) -> uint8_t {
    if (k >= 4 && i >= 10 && i <= 19 && j >= 10 && j <= 19) return 1;
    if (k >= 6 && i >= 5 && i <= 24 && j >= 5 && j <= 24) return 1;
    if (k >= 1 && k <= 3 && i >= 10 && i <= 19 && j >= 10 && j <= 19) return 2;
    return 0;
  });
  const CtVolume ct =
      makeCt({30, 30, 12}, [](int64_t i, int64_t j, int64_t k) { return i == 12 && j == 12 && k == 0 ? 3071 : 900; });
  const std::vector<BoneChecks> checks = checkBones(labels, ct);
  EXPECT_EQ(checks[1].leak_slice, 6);
  EXPECT_GT(checks[1].border_area_mm2, 0);
  ASSERT_EQ(checks[1].contacts.size(), 0u) << "100 mm² is no wide contact at the default 400";
  EXPECT_TRUE(checks[2].metal_nearby);
  EXPECT_FALSE(checks[1].metal_nearby);
  CheckLimits narrow;
  narrow.wide_contact_mm2 = 50;
  const std::vector<BoneChecks> strict = checkBones(labels, ct, narrow);
  ASSERT_EQ(strict[2].contacts.size(), 1u);
  EXPECT_EQ(strict[2].contacts[0].other, 1);
  EXPECT_DOUBLE_EQ(strict[2].contacts[0].area_mm2, 100);
  const std::vector<std::string> flags = strict[1].flags(names());
  EXPECT_EQ(flags,
            (std::vector<std::string>{"reaches-border", "leak-suspected-at-slice-6", "wide-contact-with-tibia"}));
  EXPECT_EQ(strict[2].flags(names()), (std::vector<std::string>{"metal-nearby", "wide-contact-with-femur"}));
}

}  // namespace
}  // namespace osteon::segmentation
