// The fractured knee (osteon phantom --fracture): two fragments of the tibial
// plateau with labels, seeds and truth reductions of their own, which put them
// back into the intact tibia.
#include <gtest/gtest.h>

#include <cmath>

#include "phantom/KneePhantom.h"
#include "support/VolumeChecks.h"

namespace osteon::phantom {
namespace {

// Half the default in-plane resolution (0.70 × 0.70 × 0.675 mm): the fracture
// lines, 1.5–1.8 mm wide once displaced, stay two voxels wide.
PhantomParams fracturedParams() {
  PhantomParams p;
  p.size = {256, 256, 156};
  p.fracture = true;
  return p;
}

const KneePhantom& fractured() {
  static const KneePhantom knee = std::move(*makeKneePhantom(fracturedParams()));
  return knee;
}

int64_t countLabel(const LabelImage& image, uint8_t label) {
  int64_t n = 0;
  for (uint8_t v : image.voxels) n += v == label;
  return n;
}

TEST(PlateauFracture, EachFragmentIsALabelOfItsOwnInOnePieceWithSeeds) {
  const KneePhantom& knee = fractured();
  ASSERT_EQ(knee.truth.table.labels.size(), 6u);
  const double voxel_ml = knee.truth.image.geometry.voxelVolumeMm3() / 1000;
  for (const char* name : {"tibia-lateral-fragment", "tibia-medial-fragment"}) {
    const LabelInfo* info = knee.truth.table.findByName(name);
    ASSERT_NE(info, nullptr) << name;
    const double ml = static_cast<double>(countLabel(knee.truth.image, info->value)) * voxel_ml;
    RecordProperty(std::string(name) + "_ml", std::to_string(ml));
    EXPECT_GT(ml, 3.0) << name;   // pieces a surgeon sees, not chips
    EXPECT_LT(ml, 40.0) << name;  // but not the tibia's whole head
    const LabelImage crop = test::cropAroundLabel(knee.truth.image, info->value);
    EXPECT_EQ(test::countComponents(crop, [](uint8_t v) { return v == 1; }), 1) << name;
    bool seeded = false, interior = false;
    for (const BoneSeeds& s : knee.seeds) seeded |= s.name == name && !s.points_lps_mm.empty();
    for (const BoneSeeds& s : knee.interior_seeds) interior |= s.name == name && s.points_lps_mm.size() == 1;
    EXPECT_TRUE(seeded && interior) << name;
  }
  // The fragments came off the tibia: what stays of it is one piece, smaller than the intact tibia.
  const LabelInfo* tibia = knee.truth.table.findByName("tibia");
  ASSERT_NE(tibia, nullptr);
  EXPECT_EQ(
      test::countComponents(test::cropAroundLabel(knee.truth.image, tibia->value), [](uint8_t v) { return v == 1; }),
      1);
  ASSERT_EQ(knee.reductions.size(), 2u);
}

TEST(PlateauFracture, TheTruthReductionsPutTheFragmentsBackIntoTheIntactTibia) {
  const KneePhantom& knee = fractured();
  PhantomParams whole = fracturedParams();
  whole.fracture = false;
  auto intact = makeKneePhantom(whole);
  ASSERT_TRUE(intact) << intact.error().message;
  const LabelImage& broken = knee.truth.image;
  const uint8_t tibia = knee.truth.table.findByName("tibia")->value;
  std::vector<test::PieceReduction> pieces;
  for (const FragmentReduction& r : knee.reductions) {
    pieces.push_back({knee.truth.table.findByName(r.name)->value, r.pose});
    RecordProperty(r.name + "_displaced_mm", std::to_string(norm(r.pose.translation_mm)));
  }
  const double dice = test::reducedDice(broken, tibia, pieces, intact->truth.image, tibia);
  RecordProperty("reduced_dice", std::to_string(dice));
  EXPECT_GE(dice, 0.98);
  // And displaced, they are not where they belong: the fracture's own Dice is lower.
  int64_t kept = 0;
  for (size_t v = 0; v < broken.voxels.size(); ++v)
    kept += broken.voxels[v] == tibia && intact->truth.image.voxels[v] == tibia;
  EXPECT_LT(2.0 * static_cast<double>(kept) /
                static_cast<double>(countLabel(broken, tibia) + countLabel(intact->truth.image, tibia)),
            0.97);
}

TEST(PlateauFracture, OneKneeOnlyAndAGapOfSenseAreRequired) {
  PhantomParams p = fracturedParams();
  p.legs = 2;
  EXPECT_FALSE(validate(p).ok());
  p = fracturedParams();
  p.fracture_gap_mm = 0.05;
  EXPECT_FALSE(validate(p).ok());
  EXPECT_TRUE(validate(fracturedParams()).ok());
}

}  // namespace
}  // namespace osteon::phantom
