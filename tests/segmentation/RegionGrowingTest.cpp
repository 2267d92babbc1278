#include "segmentation/RegionGrowing.h"

#include <gtest/gtest.h>

#include <string>

namespace osteon::segmentation {
namespace {

// A 6 × 4 slice drawn with '#' = 1000 HU, '+' = 300 HU, '.' = 0 HU.
struct Slice {
  std::vector<int16_t> hu;
  int64_t width = 0, height = 0;
};
Slice draw(const std::vector<std::string>& rows) {
  Slice s;
  s.height = static_cast<int64_t>(rows.size());
  s.width = static_cast<int64_t>(rows[0].size());
  for (const std::string& r : rows)
    for (char c : r) s.hu.push_back(c == '#' ? 1000 : c == '+' ? 300 : 0);
  return s;
}

TEST(RegionGrowing, JoinsDiagonalNeighboursAndStopsAtTheRange) {
  const Slice s = draw({"##....", "..#...", "...+#.", "......"});
  std::vector<RegionId> claim(s.hu.size(), 0);
  const std::vector<int32_t> region =
      growRegionInSlice({s.hu.data(), nullptr, s.width, s.height}, claim.data(), 0, {500, 2000}, 7);
  // (0,0), (1,0) and the diagonal (2,1); the 300 HU pixel (3,2) breaks the way to (4,2).
  ASSERT_EQ(region.size(), 3u);
  EXPECT_EQ(region.front(), 0);
  EXPECT_EQ(claim[0], 7);
  EXPECT_EQ(claim[1], 7);
  EXPECT_EQ(claim[8], 7);
  EXPECT_EQ(claim[16], 0);
}

TEST(RegionGrowing, RangeIsInclusiveAtBothEnds) {
  const Slice s = draw({"#+#"});
  std::vector<RegionId> claim(s.hu.size(), 0);
  EXPECT_EQ(growRegionInSlice({s.hu.data(), nullptr, 3, 1}, claim.data(), 0, {300, 1000}, 1).size(), 3u);
}

TEST(RegionGrowing, DoesNotEnterClaimedOrForbiddenPixels) {
  const Slice s = draw({"#####"});
  std::vector<RegionId> claim(5, 0);
  claim[3] = 2;
  std::vector<uint8_t> allowed{1, 1, 0, 1, 1};
  EXPECT_EQ(growRegionInSlice({s.hu.data(), allowed.data(), 5, 1}, claim.data(), 0, {500, 2000}, 1).size(), 2u);
  EXPECT_EQ(claim[3], 2);
  // A seed that is already claimed, out of range or forbidden grows nothing.
  EXPECT_TRUE(growRegionInSlice({s.hu.data(), allowed.data(), 5, 1}, claim.data(), 3, {500, 2000}, 1).empty());
  EXPECT_TRUE(growRegionInSlice({s.hu.data(), allowed.data(), 5, 1}, claim.data(), 4, {1100, 2000}, 1).empty());
  EXPECT_TRUE(growRegionInSlice({s.hu.data(), allowed.data(), 5, 1}, claim.data(), 2, {500, 2000}, 1).empty());
}

}  // namespace
}  // namespace osteon::segmentation
