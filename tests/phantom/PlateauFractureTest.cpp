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
  const VolumeGeometry& g = broken.geometry;
  const uint8_t tibia = knee.truth.table.findByName("tibia")->value;
  // Each voxel of the reduced tibia: what stays of it, or a fragment whose
  // displaced voxel (reduction⁻¹ of this point) holds it.
  struct Back {
    uint8_t label;
    Pose displaced;  // the reduction's inverse: intact → displaced
  };
  std::vector<Back> fragments;
  for (const FragmentReduction& r : knee.reductions) {
    const Mat3 inverse = transposed(r.pose.rotation);
    fragments.push_back(
        {knee.truth.table.findByName(r.name)->value, {inverse, -1.0 * (inverse * r.pose.translation_mm)}});
    const Pose& moved = fragments.back().displaced;
    RecordProperty(r.name + "_displaced_mm", std::to_string(norm(moved.translation_mm)));
  }
  int64_t both = 0, reduced = 0, whole_tibia = 0;
  for (int64_t k = 0; k < g.size[2]; ++k)
    for (int64_t j = 0; j < g.size[1]; ++j)
      for (int64_t i = 0; i < g.size[0]; ++i) {
        const Vec3 p = g.indexToLps({double(i), double(j), double(k)});
        bool in = broken.at(i, j, k) == tibia;
        for (const Back& f : fragments) {
          if (in) break;
          const Vec3 idx = g.lpsToIndex(f.displaced.apply(p));
          const Index3 v{std::llround(idx[0]), std::llround(idx[1]), std::llround(idx[2])};
          in = g.contains(v) && broken.at(v[0], v[1], v[2]) == f.label;
        }
        const bool truth = intact->truth.image.at(i, j, k) == tibia;
        reduced += in;
        whole_tibia += truth;
        both += in && truth;
      }
  const double dice = 2.0 * static_cast<double>(both) / static_cast<double>(reduced + whole_tibia);
  RecordProperty("reduced_dice", std::to_string(dice));
  EXPECT_GE(dice, 0.98);
  // And displaced, they are not where they belong: the fracture's own Dice is lower.
  int64_t kept = 0;
  for (size_t v = 0; v < broken.voxels.size(); ++v)
    kept += broken.voxels[v] == tibia && intact->truth.image.voxels[v] == tibia;
  EXPECT_LT(2.0 * static_cast<double>(kept) / static_cast<double>(countLabel(broken, tibia) + whole_tibia), 0.97);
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
