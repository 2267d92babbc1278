#include "segmentation/ThinContacts.h"

#include <gtest/gtest.h>

#include "SyntheticCt.h"

namespace osteon::segmentation {
namespace {

using test::distance2d;

// Voxels of hollow tubes (cortex between radius 4 and 6 around an empty marrow)
// along z, 10 slices, 1 mm voxels, and an optional thin bridge between them.
std::vector<int64_t> tubes(const VolumeGeometry& g, const std::vector<std::pair<double, double>>& centres,
                           int bridge_width) {
  std::vector<int64_t> voxels;
  for (int64_t k = 0; k < g.size[2]; ++k)
    for (int64_t j = 0; j < g.size[1]; ++j)
      for (int64_t i = 0; i < g.size[0]; ++i) {
        bool in = false;
        for (const auto& [x, y] : centres) {
          const double r = distance2d(i, j, x, y);
          in |= r >= 4 && r <= 6;
        }
        in |= bridge_width > 0 && i >= 16 && i <= 18 && std::abs(j - 12) < bridge_width;
        if (in) voxels.push_back(g.offset(i, j, k));
      }
  return voxels;
}

VolumeGeometry grid() {
  VolumeGeometry g;
  g.size = {36, 24, 10};
  return g;
}

TEST(ThinContacts, TwoBonesTouchingThroughAThinBridgeGiveTwoCores) {
  const VolumeGeometry g = grid();
  const std::vector<int64_t> group = tubes(g, {{10, 12}, {25, 12}}, 1);
  const auto cores = coresBeyondThinContacts(g, group, 2.5, 20);
  ASSERT_EQ(cores.size(), 2u);
  // Each core marks its own tube (x 4..16 or 19..31), and may reach into the
  // bridge (x 16..18) but never into the other tube.
  for (const std::vector<int64_t>& core : cores) {
    ASSERT_FALSE(core.empty());
    const bool left = core.front() % g.size[0] < 16;
    for (int64_t v : core) {
      const int64_t x = v % g.size[0];
      EXPECT_TRUE(left ? x <= 18 : x >= 16) << x;
    }
  }
  EXPECT_GT(cores[0].size(), 300u);  // the whole cortex of a tube: 10 slices of its ring
  EXPECT_GT(cores[1].size(), 300u);
}

TEST(ThinContacts, OneHollowBoneIsNotSplitThroughItsMarrow) {
  // Filled, the tube is a solid disc of radius 6: one core, however thin its cortex.
  const VolumeGeometry g = grid();
  EXPECT_TRUE(coresBeyondThinContacts(g, tubes(g, {{10, 12}}, 0), 2.5, 20).empty());
}

TEST(ThinContacts, AWideContactIsNoThinContact) {
  // Two tubes 9 mm apart overlap; filled, their neck is 8 mm wide: one thick shape.
  const VolumeGeometry g = grid();
  EXPECT_TRUE(coresBeyondThinContacts(g, tubes(g, {{10, 12}, {19, 12}}, 0), 2.5, 20).empty());
}

}  // namespace
}  // namespace osteon::segmentation
