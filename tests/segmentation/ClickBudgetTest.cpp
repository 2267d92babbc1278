// The click budget's simulated user on a small knee phantom whose reference is
// changed so the first segment is wrong in a known way: a piece of bone it
// misses, an outline a voxel too wide. Each correction must be the tool the
// protocol names, and what it keeps must raise the bone's Dice.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "common/DistanceTransform.h"
#include "evaluation/ClickBudget.h"
#include "phantom/KneePhantom.h"

namespace osteon::evaluation {
namespace {

using Kind = formats::StudioActionKind;

const phantom::KneePhantom& knee() {
  static const phantom::KneePhantom k = [] {
    phantom::PhantomParams p;
    p.size = {160, 160, 80};
    return std::move(*phantom::makeKneePhantom(p));
  }();
  return k;
}

// The phantom as a labelled case, its truth as the reference.
ReferenceCase kneeCase() {
  ReferenceCase c;
  c.name = "knee";
  c.ct = knee().ct;
  c.labels = Volume<int16_t>(c.ct.geometry, 0);
  for (size_t v = 0; v < c.labels.voxels.size(); ++v) c.labels.voxels[v] = knee().truth.image.voxels[v];
  for (const LabelInfo& info : knee().truth.table.labels) {
    c.value[info.name] = info.value;
    c.is_bone[info.value] = true;
  }
  c.interior_seeds = knee().interior_seeds;
  return c;
}

// A 900 HU ball of radius_mm in the muscle, at the point deepest in it; the
// reference gives it to `bone`. Returns the ball's voxels.
int64_t addBoneBall(ReferenceCase& c, double radius_mm, const std::string& bone) {
  const VolumeGeometry& g = c.ct.geometry;
  Volume<uint8_t> muscle(g, 0);
  for (size_t v = 0; v < muscle.voxels.size(); ++v)
    muscle.voxels[v] = knee().tissue.voxels[v] == static_cast<uint8_t>(phantom::Tissue::Muscle);
  const std::vector<float> depth2 = squaredDistanceToOutside(muscle);
  const int64_t centre = std::max_element(depth2.begin(), depth2.end()) - depth2.begin();
  EXPECT_GT(std::sqrt(depth2[centre]), radius_mm + 2) << "no room for the ball in the muscle";
  const Index3 ci = g.indexOf(centre);
  const Vec3 at = g.indexToLps({double(ci[0]), double(ci[1]), double(ci[2])});
  int64_t voxels = 0;
  for (int64_t v = 0; v < g.voxelCount(); ++v) {
    const Index3 i = g.indexOf(v);
    if (norm(g.indexToLps({double(i[0]), double(i[1]), double(i[2])}) - at) > radius_mm) continue;
    c.ct.voxels[v] = 900;
    c.labels.voxels[v] = static_cast<int16_t>(c.value.at(bone));
    ++voxels;
  }
  return voxels;
}

TEST(ClickBudget, NoBoneAtTheGoalIsCorrectedAndTheFirstClicksSegmentEveryBone) {
  ClickBudgetOptions options;
  options.goal_dice = 0.90;
  auto r = runClickBudget(kneeCase(), segmentation::SegmentationParams{}, options);
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_TRUE(r->corrections.empty());
  ASSERT_EQ(r->dice.size(), 4u);
  for (const auto& [bone, dice] : r->dice) {
    ASSERT_EQ(dice.size(), 1u) << bone;
    EXPECT_GE(dice.front(), 0.95) << bone;
    EXPECT_DOUBLE_EQ(r->final_dice.at(bone), dice.front()) << bone;
  }
}

TEST(ClickBudget, APieceOfBoneTheFirstClickMissedGetsASeedAndASegmentThatGrowIt) {
  ReferenceCase c = kneeCase();
  const int64_t ball = addBoneBall(c, 10, "femur");
  ASSERT_GT(ball, 1000);
  ClickBudgetOptions options;
  options.corrections_per_bone = 1;
  options.goal_dice = 0.999;  // every bone gets its one correction
  auto r = runClickBudget(c, segmentation::SegmentationParams{}, options);
  ASSERT_TRUE(r) << r.error().message;
  const auto femur = std::find_if(r->corrections.begin(), r->corrections.end(),
                                  [](const SimulatedCorrection& s) { return s.bone == "femur"; });
  ASSERT_NE(femur, r->corrections.end());
  EXPECT_TRUE(femur->missed);
  EXPECT_GE(femur->region_voxels, ball * 9 / 10);  // the ball, as the largest error
  ASSERT_EQ(femur->actions.size(), 2u) << ::testing::PrintToString(femur->said);
  EXPECT_EQ(femur->actions[0].kind, Kind::AddSeed);
  EXPECT_EQ(femur->actions[1].kind, Kind::Segment);
  const std::vector<double>& dice = r->dice.at("femur");
  ASSERT_EQ(dice.size(), 2u);
  EXPECT_GT(dice[1], dice[0] + 0.01);
  EXPECT_GE(dice[1], 0.95);
}

// The whole outline a voxel off: the previews of thresholds and margins find the
// margin that takes the layer off (a raised threshold narrows the paper's outline,
// which sits at the edge's half-maximum, only a little).
TEST(ClickBudget, AnOutlineAVoxelTooWideIsShrunkByTheBonesMargin) {
  ReferenceCase c = kneeCase();
  // The reference's femur one voxel narrower all round: its outer layer is background.
  const VolumeGeometry& g = c.labels.geometry;
  const int16_t femur = static_cast<int16_t>(c.value.at("femur"));
  std::vector<int64_t> outer;
  for (int64_t v = 0; v < g.voxelCount(); ++v) {
    if (c.labels.voxels[v] != femur) continue;
    bool edge = false;
    const Index3 i = g.indexOf(v);
    for (int a = 0; a < 3; ++a)
      for (int s : {-1, 1}) {
        Index3 q = i;
        q[a] += s;
        edge |= q[a] >= 0 && q[a] < g.size[a] && c.labels.voxels[g.offset(q[0], q[1], q[2])] != femur;
      }
    if (edge) outer.push_back(v);
  }
  for (int64_t v : outer) c.labels.voxels[v] = 0;
  ClickBudgetOptions options;
  options.corrections_per_bone = 1;
  options.goal_dice = 0.999;
  auto r = runClickBudget(c, segmentation::SegmentationParams{}, options);
  ASSERT_TRUE(r) << r.error().message;
  const auto correction = std::find_if(r->corrections.begin(), r->corrections.end(),
                                       [](const SimulatedCorrection& s) { return s.bone == "femur"; });
  ASSERT_NE(correction, r->corrections.end());
  EXPECT_FALSE(correction->missed);
  ASSERT_FALSE(correction->actions.empty());
  EXPECT_EQ(correction->actions.back().kind, Kind::Margin) << ::testing::PrintToString(correction->said);
  EXPECT_LT(correction->actions.back().margin_mm, 0);
  const std::vector<double>& dice = r->dice.at("femur");
  ASSERT_EQ(dice.size(), 2u);
  EXPECT_GT(dice[1], dice[0] + 0.03);
}

}  // namespace
}  // namespace osteon::evaluation
