#include "segmentation/TouchingBones.h"

#include <gtest/gtest.h>

#include "SyntheticCt.h"

namespace osteon::segmentation {
namespace {

using test::distance2d;
using test::makeCt;

// Two cortical discs (radius 5, 1200 HU) joined by a 3-pixel-wide neck of
// 700 HU at x = 16..18, the same in 3 slices.
CtVolume touchingDiscs() {
  return makeCt({34, 24, 3}, [](int64_t i, int64_t j, int64_t) {
    if (distance2d(i, j, 10, 12) <= 5 || distance2d(i, j, 24, 12) <= 5) return 1200;
    if (i >= 16 && i <= 18 && std::abs(j - 12) <= 1) return 700;
    return 0;
  });
}

TEST(TouchingBones, TwoTouchingDiscsAreSplitAlongTheNeck) {
  const CtVolume ct = touchingDiscs();
  const GrowthDomain domain{&ct, nullptr, {500, 3071}, 3};
  RegionVolume claim(ct.geometry);
  const int64_t left_seed = ct.geometry.offset(10, 12, 1), right_seed = ct.geometry.offset(24, 12, 1);
  // Plain growth: the first bone takes both discs and meets the second's seed.
  const PropagationResult first = propagateSeeds(domain, claim, {left_seed}, 1);
  const PropagationResult second = propagateSeeds(domain, claim, {right_seed}, 2);
  ASSERT_EQ(second.seeds_met, (std::vector<RegionId>{1}));
  EXPECT_EQ(claim.at(24, 12, 1), 1);

  const int64_t moved = splitTouchingBones(domain, claim, {{1, {left_seed}}, {2, {right_seed}}});
  EXPECT_GT(moved, 0);
  for (int64_t k = 0; k < 3; ++k)
    for (int64_t j = 0; j < 24; ++j)
      for (int64_t i = 0; i < 34; ++i) {
        if (ct.at(i, j, k) < 500) {
          EXPECT_EQ(claim.at(i, j, k), 0);
          continue;
        }
        if (i <= 16) {
          EXPECT_EQ(claim.at(i, j, k), 1) << i << "," << j << "," << k;
        } else if (i >= 18) {
          EXPECT_EQ(claim.at(i, j, k), 2) << i << "," << j << "," << k;
        } else {
          EXPECT_NE(claim.at(i, j, k), 0);  // the middle of the neck goes to either
        }
      }
  int64_t total = 0;
  for (RegionId id : claim.voxels) total += id != 0;
  EXPECT_EQ(total, first.voxels);
}

TEST(TouchingBones, WithTheThicknessWeightBonesMeetAtTheThinNeckNotHalfwayBetweenTheirSeeds) {
  // The discs and their neck all at 1200 HU (no dark line), the left seed on the
  // left disc's rim by the neck, the right one at the right disc's far side:
  // halfway between them lies inside the right disc; the neck, one voxel thick
  // against the discs' five, is where the bones meet.
  const CtVolume ct = makeCt({34, 24, 3}, [](int64_t i, int64_t j, int64_t) {
    if (distance2d(i, j, 10, 12) <= 5 || distance2d(i, j, 24, 12) <= 5) return 1200;
    return i >= 15 && i <= 19 && j == 12 ? 1200 : 0;
  });
  const GrowthDomain domain{&ct, nullptr, {500, 3071}, 3};
  const int64_t left_seed = ct.geometry.offset(14, 12, 1), right_seed = ct.geometry.offset(29, 12, 1);
  auto split = [&](double weight) {
    RegionVolume claim(ct.geometry);
    for (size_t v = 0; v < claim.voxels.size(); ++v) claim.voxels[v] = ct.voxels[v] >= 500 ? 1 : 0;
    SplitOptions options;
    options.thickness_weight = weight;
    splitTouchingBones(domain, claim, {{1, {left_seed}}, {2, {right_seed}}}, options);
    return claim;
  };
  const RegionVolume halfway = split(0), at_neck = split(1);
  EXPECT_EQ(halfway.at(20, 12, 1), 1) << "without it the left bone takes the right disc's near side";
  EXPECT_EQ(halfway.at(21, 12, 1), 1);
  for (int64_t k = 0; k < 3; ++k)
    for (int64_t j = 0; j < 24; ++j)
      for (int64_t i = 0; i < 34; ++i) {
        if (distance2d(i, j, 10, 12) <= 5) {
          EXPECT_EQ(at_neck.at(i, j, k), 1) << i << "," << j << "," << k;
        }
        if (distance2d(i, j, 24, 12) <= 5) {
          EXPECT_EQ(at_neck.at(i, j, k), 2) << i << "," << j << "," << k;
        }
      }
}

TEST(TouchingBones, TheSplitFollowsTheDarkestLineNotTheMiddle) {
  // A single bright bar 4..29 with one dark column at x = 9 (near the left
  // seed): the boundary must fall on that column, not halfway between the seeds.
  const CtVolume ct = makeCt({34, 5, 1}, [](int64_t i, int64_t j, int64_t) {
    if (j < 1 || j > 3 || i < 4 || i > 29) return 0;
    return i == 9 ? 600 : 1300;
  });
  const GrowthDomain domain{&ct, nullptr, {500, 3071}, 3};
  RegionVolume claim(ct.geometry);
  propagateSeeds(domain, claim, {ct.geometry.offset(5, 2, 0)}, 1);
  splitTouchingBones(domain, claim, {{1, {ct.geometry.offset(5, 2, 0)}}, {2, {ct.geometry.offset(28, 2, 0)}}});
  for (int64_t i = 4; i <= 8; ++i) EXPECT_EQ(claim.at(i, 2, 0), 1) << i;
  for (int64_t i = 10; i <= 29; ++i) EXPECT_EQ(claim.at(i, 2, 0), 2) << i;
}

TEST(TouchingBones, ADimSeedHoldsItsBoneAgainstABrightOne) {
  // Two bars, 1300 HU, joined at x = 16 by a 700 HU bridge; the left seed sits on
  // a dim 550 HU voxel at the bar's end (the inner edge of a cortex), the right
  // one on the bright bar. The left bar still goes to the left seed.
  const CtVolume ct = makeCt({34, 5, 1}, [](int64_t i, int64_t j, int64_t) {
    if (j < 1 || j > 3 || i < 4 || i > 29) return 0;
    if (i == 4) return 550;
    return i == 16 ? 700 : 1300;
  });
  const GrowthDomain domain{&ct, nullptr, {500, 3071}, 3};
  RegionVolume claim(ct.geometry);
  propagateSeeds(domain, claim, {ct.geometry.offset(4, 2, 0)}, 1);
  splitTouchingBones(domain, claim, {{1, {ct.geometry.offset(4, 2, 0)}}, {2, {ct.geometry.offset(28, 2, 0)}}});
  for (int64_t i = 4; i <= 15; ++i) EXPECT_EQ(claim.at(i, 2, 0), 1) << i;
  for (int64_t i = 17; i <= 29; ++i) EXPECT_EQ(claim.at(i, 2, 0), 2) << i;
}

TEST(TouchingBones, NoiseInsideADimBoneDoesNotSlowItsOwnFront) {
  // A bar whose interior (x = 4..35) is low-dose noise, 250–400 HU in a
  // scrambled pattern, with a 600 HU cortex at its right end (36..39); across a joint
  // (x = 40, 100 HU, bridged only by the 3 slices' partial volume) a small bright
  // bone (41..48). The seed of the big bone sits at its far end, the small bone's
  // in it. Every voxel of the big bar's interior is a shallow valley; only the
  // joint is deeper than that texture, so the cortex stays with its own bone.
  const CtVolume ct = makeCt({52, 5, 3}, [](int64_t i, int64_t j, int64_t k) {
    if (j < 1 || j > 3 || i < 4 || i > 48) return 0;
    if (i <= 35) return static_cast<int>(250 + 25 * ((i * 37 + j * 91 + k * 53) % 7));
    if (i <= 39) return 600;
    return i == 40 ? 100 : 600;
  });
  const GrowthDomain domain{&ct, nullptr, {90, 3071}, 3};
  RegionVolume claim(ct.geometry);
  const int64_t deep_seed = ct.geometry.offset(5, 2, 1), small_seed = ct.geometry.offset(46, 2, 1);
  propagateSeeds(domain, claim, {deep_seed}, 1);
  splitTouchingBones(domain, claim, {{1, {deep_seed}}, {2, {small_seed}}});
  for (int64_t i = 4; i <= 39; ++i) EXPECT_EQ(claim.at(i, 2, 1), 1) << i;
  for (int64_t i = 41; i <= 48; ++i) EXPECT_EQ(claim.at(i, 2, 1), 2) << i;
}

TEST(TouchingBones, ASeedInADimBodyKeepsItsOwnArch) {
  // Two vertebrae side by side, as at 3 mm: dim bodies (150 HU) joined through a
  // disc (120), each body carrying a bright arch (400) on a pedicle (300), the
  // arches joined by a bright facet bridge (380). Seed A sits in its dim body,
  // seed B on its bright arch. The brightest path from B reaches arch A before
  // A's front leaves its body; arch A still goes to A, which is nearer.
  const CtVolume ct = makeCt({29, 19, 1}, [](int64_t i, int64_t j, int64_t) {
    if (j >= 1 && j <= 6 && i >= 1 && i <= 27) return i >= 10 && i <= 18 ? 120 : 150;
    if (j >= 7 && j <= 12 && ((i >= 4 && i <= 6) || (i >= 22 && i <= 24))) return 300;
    if (j >= 13 && j <= 17 && ((i >= 2 && i <= 8) || (i >= 20 && i <= 26))) return 400;
    if (j >= 14 && j <= 16 && i >= 9 && i <= 19) return 380;
    return 0;
  });
  const GrowthDomain domain{&ct, nullptr, {100, 3071}, 3};
  RegionVolume claim(ct.geometry);
  const int64_t a = ct.geometry.offset(5, 3, 0), b = ct.geometry.offset(23, 15, 0);
  propagateSeeds(domain, claim, {a}, 1);
  splitTouchingBones(domain, claim, {{1, {a}}, {2, {b}}});
  for (int64_t j = 13; j <= 17; ++j)
    for (int64_t i = 2; i <= 6; ++i) EXPECT_EQ(claim.at(i, j, 0), 1) << "arch A " << i << "," << j;
  for (int64_t j = 1; j <= 6; ++j) {
    EXPECT_EQ(claim.at(3, j, 0), 1) << "body A";
    EXPECT_EQ(claim.at(25, j, 0), 2) << "body B";
  }
}

// A thick block (x 2..31) whose only seed is on its far side, joined by a bright
// 3-pixel neck (x 32..35) to a small disc whose seed lies by the neck: from the
// seeds alone the disc's front takes the block's near half; started from the
// block's core beyond the thin contact, the block keeps all of itself.
TEST(TouchingBones, ACoreHoldingOneBonesSeedsIsThatBonesFromTheStart) {
  const CtVolume ct = makeCt({52, 40, 9}, [](int64_t i, int64_t j, int64_t k) {
    if (k < 1 || k > 7) return 0;
    if (i >= 2 && i <= 31 && j >= 5 && j <= 34) return 1200;
    if (i >= 32 && i <= 35 && std::abs(j - 20) <= 1) return 1200;
    return distance2d(i, j, 42, 20) <= 6 ? 1200 : 0;
  });
  const GrowthDomain domain{&ct, nullptr, {500, 3071}, 3};
  const int64_t block_seed = ct.geometry.offset(2, 20, 4), disc_seed = ct.geometry.offset(37, 20, 4);
  auto split = [&](const SplitOptions& options) {
    RegionVolume claim(ct.geometry);
    propagateSeeds(domain, claim, {block_seed}, 1);
    splitTouchingBones(domain, claim, {{1, {block_seed}}, {2, {disc_seed}}}, options);
    int64_t block_lost = 0, disc_lost = 0;
    for (int64_t k = 1; k <= 7; ++k)
      for (int64_t j = 0; j < 40; ++j)
        for (int64_t i = 0; i < 52; ++i) {
          block_lost += i <= 31 && ct.at(i, j, k) > 0 && claim.at(i, j, k) != 1;
          disc_lost += i >= 36 && ct.at(i, j, k) > 0 && claim.at(i, j, k) != 2;
        }
    return std::pair{block_lost, disc_lost};
  };
  const auto [seeds_only_block_lost, seeds_only_disc_lost] = split({});
  EXPECT_GT(seeds_only_block_lost, 1000);
  EXPECT_EQ(seeds_only_disc_lost, 0);
  SplitOptions cores;
  cores.core_depth_mm = 2.5;
  cores.min_core_voxels = 20;
  const auto [block_lost, disc_lost] = split(cores);
  EXPECT_EQ(block_lost, 0);
  EXPECT_EQ(disc_lost, 0);
}

}  // namespace
}  // namespace osteon::segmentation
