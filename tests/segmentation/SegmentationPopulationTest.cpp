// The 3D method (segmentation.method: watershed) over the shared labelled
// populations, one interior seed per bone, default parameters otherwise: every
// seed in bone in its bone's label, and the figures of the README's comparison
// table as floors a change must keep
// (docs/segmentation.md: the 3D method; build/bench/segmentation_population prints them all).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <map>
#include <vector>

#include "evaluation/ReferenceCase.h"
#include "segmentation/Segmenter.h"
#include "support/SharedData.h"

namespace osteon::segmentation {
namespace {

SegmentationParams watershed() {
  SegmentationParams p;
  p.method = SegmentationMethod::Watershed;
  return p;
}

// Issue 31's first invariant: a seed in bone (at or above the threshold used) lies
// in its bone's label, unless the bone is reported failed by name.
void expectEachSeedInBoneInItsLabel(const std::string& name, const PreparedCt& ct, const std::vector<BoneSeeds>& seeds,
                                    const SegmentationResult& result) {
  const VolumeGeometry& g = result.labels.image.geometry;
  for (const BoneSeeds& bone : seeds) {
    if (std::find(result.failed_bones.begin(), result.failed_bones.end(), bone.name) != result.failed_bones.end())
      continue;
    const LabelInfo* label = result.labels.table.findByName(bone.name);
    ASSERT_NE(label, nullptr) << name << ": " << bone.name << " neither labelled nor reported failed";
    for (const Vec3& p : bone.points_lps_mm) {
      const Index3 v = nearestVoxel(g, p);
      if (ct.smoothed.at(v[0], v[1], v[2]) < result.bone_hu.lower) continue;  // off bone: placed on it, noted
      EXPECT_EQ(result.labels.image.at(v[0], v[1], v[2]), label->value) << name << ": " << bone.name << "'s seed";
    }
  }
}

// Each case's Dice of `bone`; a case whose segmentation is refused counts 0.
std::vector<double> diceOver(const std::vector<std::filesystem::path>& cases, const std::string& bone) {
  std::vector<double> dice;
  const SegmentationParams params = watershed();
  for (const auto& folder : cases) {
    auto reference = evaluation::readReferenceCase(folder);
    EXPECT_TRUE(reference.ok()) << reference.error().message;
    if (!reference) continue;
    auto prepared = prepareCt(reference->ct, params);
    EXPECT_TRUE(prepared.ok());
    auto result = segmentFromSeeds(*prepared, reference->interior_seeds, params);
    if (result) expectEachSeedInBoneInItsLabel(reference->name, *prepared, reference->interior_seeds, *result);
    const double d = result ? evaluation::boneDice(*reference, result->labels)[bone] : 0.0;
    std::printf("%s %s: Dice %.3f\n", reference->name.c_str(), bone.c_str(), d);
    dice.push_back(d);
  }
  return dice;
}

TEST(SegmentationPopulation, ThirtyMandiblesFromOneInteriorSeedEach) {
  OSTEON_REQUIRE_SHARED_FOLDER(folder, test::mandiblePopulationFolder, "mandible population");
  const std::vector<double> dice = diceOver(evaluation::caseFolders(folder), "mandible");
  ASSERT_EQ(dice.size(), 30u);
  const double median = evaluation::percentile(dice, 50), p10 = evaluation::percentile(dice, 10);
  std::printf("mandibles: median %.3f, 10th percentile %.3f\n", median, p10);
  // Measured 0.800 and 0.593 (the paper's path: 0.170 and 0.000).
  EXPECT_GE(median, 0.78);
  EXPECT_GE(p10, 0.55);
}

TEST(SegmentationPopulation, TheThreeSliceVertebraIsFilledAndWhole) {
  OSTEON_REQUIRE_SHARED_FOLDER(folder, test::labelledVertebraFolder, "labelled vertebra");
  const std::vector<double> dice = diceOver({folder}, "vertebra");
  ASSERT_EQ(dice.size(), 1u);
  EXPECT_GE(dice.front(), 0.69);  // measured 0.713 (the paper's path: 0.324)
}

TEST(SegmentationPopulation, TheThreeMillimetreRibHeadsAndT12MeetWhereTheBoneIsThinnest) {
  // T12 and the heads of both 12th ribs are one structure; shared out by fronts
  // that slow where the bone is thin, they meet at the costovertebral joints.
  OSTEON_REQUIRE_SHARED_FOLDER(folder, test::referenceLabelsFolder, "reference-label CT");
  auto reference = evaluation::readReferenceCase(folder);
  ASSERT_TRUE(reference.ok()) << reference.error().message;
  const SegmentationParams params = watershed();
  auto prepared = prepareCt(reference->ct, params);
  ASSERT_TRUE(prepared.ok());
  auto result = segmentFromSeeds(*prepared, reference->interior_seeds, params);
  ASSERT_TRUE(result.ok()) << result.error().message;
  expectEachSeedInBoneInItsLabel(reference->name, *prepared, reference->interior_seeds, *result);
  std::map<std::string, double> dice = evaluation::boneDice(*reference, result->labels);
  EXPECT_GE(dice["vertebrae_T12"], 0.80);  // measured 0.823 (0.748 meeting halfway between the seeds)
  EXPECT_GE(dice["rib_left_12"], 0.57);    // measured 0.601 (0.450)
  EXPECT_GE(dice["rib_right_12"], 0.53);   // measured 0.561 (0.432)
}

// The paper's path keeps the invariant too (the 3D method's tests above check it on the way).
TEST(SegmentationPopulation, ThePapersPathLeavesEverySeedInBoneInItsBonesLabel) {
  OSTEON_REQUIRE_SHARED_FOLDER(mandibles, test::mandiblePopulationFolder, "mandible population");
  OSTEON_REQUIRE_SHARED_FOLDER(vertebra, test::labelledVertebraFolder, "labelled vertebra");
  OSTEON_REQUIRE_SHARED_FOLDER(ct3, test::referenceLabelsFolder, "reference-label CT");
  std::vector<std::filesystem::path> cases = evaluation::caseFolders(mandibles);
  cases.push_back(vertebra);
  cases.push_back(ct3);
  const SegmentationParams params;  // method paper
  for (const auto& folder : cases) {
    auto reference = evaluation::readReferenceCase(folder);
    ASSERT_TRUE(reference.ok()) << reference.error().message;
    auto prepared = prepareCt(reference->ct, params);
    ASSERT_TRUE(prepared.ok());
    auto result = segmentFromSeeds(*prepared, reference->interior_seeds, params);
    if (result) expectEachSeedInBoneInItsLabel(reference->name, *prepared, reference->interior_seeds, *result);
  }
}

}  // namespace
}  // namespace osteon::segmentation
