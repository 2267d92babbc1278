// The fractured knee (osteon phantom --fracture) segmented from its own seeds:
// every fragment its own bone though it touches the rest of the tibia across a
// fracture line, and each one meshed closed.
#include <gtest/gtest.h>

#include <cstdio>

#include "mesh/BoneMeshing.h"
#include "mesh/MeshMetrics.h"
#include "phantom/KneePhantom.h"
#include "segmentation/Segmenter.h"
#include "support/VolumeChecks.h"

namespace osteon::segmentation {
namespace {

phantom::PhantomParams fracturedKnee(Index3 size) {
  phantom::PhantomParams p;
  p.size = size;
  p.fracture = true;
  return p;
}

// Every bone of the fractured knee segmented from the phantom's own seeds with the
// defaults: each against its truth label (Dice), each mesh closed and in one piece.
LabelledVolume segmentsEveryBoneAndMeshesItClosed(const phantom::KneePhantom& knee) {
  const SegmentationParams params;  // the defaults
  auto prepared = prepareCt(knee.ct, params);
  EXPECT_TRUE(prepared) << prepared.error().message;
  if (!prepared) return {};
  auto result = segmentFromSeeds(*prepared, knee.seeds, params);
  EXPECT_TRUE(result) << result.error().message;
  if (!result) return {};
  const LabelledVolume& out = result->labels;
  EXPECT_EQ(out.table.labels.size(), knee.truth.table.labels.size());
  for (const LabelInfo& truth : knee.truth.table.labels) {
    const LabelInfo* mine = out.table.findByName(truth.name);
    EXPECT_NE(mine, nullptr) << truth.name;
    if (!mine) continue;
    const double dice = test::dice(out.image, mine->value, knee.truth.image, truth.value);
    ::testing::Test::RecordProperty("dice_" + truth.name, std::to_string(dice));
    std::printf("%s: Dice %.4f\n", truth.name.c_str(), dice);
    EXPECT_GE(dice, 0.95) << truth.name;
  }
  auto meshes = mesh::meshBones(out, mesh::BoneMeshParams{});
  EXPECT_TRUE(meshes) << meshes.error().message;
  if (!meshes) return {};
  for (const TriangleMesh& m : meshes->meshes) {
    const mesh::MeshMetrics metrics = mesh::measure(m);
    EXPECT_TRUE(metrics.watertight()) << m.name;
    EXPECT_EQ(metrics.components, 1) << m.name;
    EXPECT_GT(metrics.volume_ml, 0) << m.name;
  }
  return result->labels;
}

TEST(FracturedKneeSegmentation, EachFragmentIsItsOwnBoneFromItsSeedsAndMeshesClosed) {
  auto knee = phantom::makeKneePhantom(fracturedKnee({256, 256, 156}));  // 0.70 mm: the fracture lines two voxels wide
  ASSERT_TRUE(knee) << knee.error().message;
  segmentsEveryBoneAndMeshesItClosed(*knee);
}

// The phantom's own resolution, 0.35 × 0.35 × 0.675 mm. Its tibia keeps no seed
// by the fibula (the lateral fragment took that part of the plateau): the rest
// of the tibia, whole, and the fragments put back by their truth reductions
// make the intact tibia again.
TEST(FracturedKneeSegmentation, AtFullResolutionEveryBoneAndTheReducedTibiaAreWhole) {
  const phantom::PhantomParams params = fracturedKnee(phantom::PhantomParams{}.size);
  auto knee = phantom::makeKneePhantom(params);
  ASSERT_TRUE(knee) << knee.error().message;
  const LabelledVolume labels = segmentsEveryBoneAndMeshesItClosed(*knee);
  ASSERT_FALSE(labels.table.labels.empty());
  phantom::PhantomParams whole = params;
  whole.fracture = false;
  auto intact = phantom::makeKneePhantom(whole);
  ASSERT_TRUE(intact) << intact.error().message;
  std::vector<test::PieceReduction> pieces;
  for (const phantom::FragmentReduction& r : knee->reductions)
    pieces.push_back({labels.table.findByName(r.name)->value, r.pose});
  const double dice = test::reducedDice(labels.image, labels.table.findByName("tibia")->value, pieces,
                                        intact->truth.image, intact->truth.table.findByName("tibia")->value);
  RecordProperty("reduced_dice", std::to_string(dice));
  std::printf("segmented tibia and fragments reduced against the intact tibia: Dice %.4f\n", dice);
  EXPECT_GE(dice, 0.98);
}

}  // namespace
}  // namespace osteon::segmentation
