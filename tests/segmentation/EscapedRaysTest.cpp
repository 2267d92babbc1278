#include "segmentation/EscapedRays.h"

#include <gtest/gtest.h>

#include <cstdlib>

#include "SyntheticCt.h"

namespace osteon::segmentation {
namespace {

using test::distance2d;
using test::makeCt;

// Bone A: a 1000 HU ring (radius 8–10) round a 200 HU interior, its cortex thin
// and dim (300 HU) where it faces bone B, a 1000 HU block 3 mm away; 3 slices,
// 1 mm voxels. `bridged`: a 1000 HU bar joins the two (bones that touch).
CtVolume ringBesideBlock(bool bridged) {
  return makeCt({60, 40, 3}, [=](int64_t i, int64_t j, int64_t) {
    const double r = distance2d(i, j, 20, 20);
    if (i >= 33 && i <= 45 && j >= 10 && j <= 30) return 1000;
    if (bridged && i >= 26 && i <= 33 && j >= 27 && j <= 28) return 1000;
    if (r >= 8 && r <= 10) return i > 26 && std::abs(j - 20) <= 2 ? 300 : 1000;
    return r < 8 ? 200 : 40;
  });
}

std::vector<std::vector<PlacedSeed>> placeBoth(const GrowthDomain& domain) {
  const VolumeGeometry& g = domain.hu->geometry;
  auto inside = placeSeed(domain, g.offset(20, 20, 1), {});
  auto on_block = placeSeed(domain, g.offset(40, 20, 1), {});
  EXPECT_TRUE(inside && on_block);
  EXPECT_EQ(inside->how, PlacedSeed::How::InsideCortex);
  return {{*inside}, {*on_block}};
}

TEST(EscapedRays, AHitThroughAThinCortexOnTheNeighbourIsDropped) {
  const CtVolume ct = ringBesideBlock(false);
  const GrowthDomain domain{&ct, nullptr, {500, 3071}, 3};
  std::vector<std::vector<PlacedSeed>> placements = placeBoth(domain);
  const size_t hits = placements[0][0].voxels.size();
  bool one_on_the_block = false;
  for (int64_t v : placements[0][0].voxels) one_on_the_block = one_on_the_block || ct.geometry.indexOf(v)[0] >= 33;
  ASSERT_TRUE(one_on_the_block) << "the ray towards +x passes the dim cortex";

  const std::vector<int64_t> dropped = dropEscapedRayHits(domain, placements);
  EXPECT_EQ(dropped, (std::vector<int64_t>{1, 0}));
  EXPECT_EQ(placements[0][0].voxels.size(), hits - 1);
  for (int64_t v : placements[0][0].voxels) EXPECT_LT(ct.geometry.indexOf(v)[0], 33);
  EXPECT_EQ(placements[1][0].voxels.size(), 1u) << "the block's own seed stays";
}

TEST(EscapedRays, BonesThatTouchKeepEveryHit) {
  const CtVolume ct = ringBesideBlock(true);
  const GrowthDomain domain{&ct, nullptr, {500, 3071}, 3};
  std::vector<std::vector<PlacedSeed>> placements = placeBoth(domain);
  const size_t hits = placements[0][0].voxels.size();
  EXPECT_EQ(dropEscapedRayHits(domain, placements), (std::vector<int64_t>{0, 0}));
  EXPECT_EQ(placements[0][0].voxels.size(), hits);
}

}  // namespace
}  // namespace osteon::segmentation
