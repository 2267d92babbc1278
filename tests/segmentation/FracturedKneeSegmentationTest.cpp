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

TEST(FracturedKneeSegmentation, EachFragmentIsItsOwnBoneFromItsSeedsAndMeshesClosed) {
  phantom::PhantomParams knee_params;
  knee_params.size = {256, 256, 156};  // 0.70 × 0.70 × 0.675 mm: the fracture lines two voxels wide
  knee_params.fracture = true;
  auto knee = phantom::makeKneePhantom(knee_params);
  ASSERT_TRUE(knee) << knee.error().message;
  const SegmentationParams params;  // the defaults
  auto prepared = prepareCt(knee->ct, params);
  ASSERT_TRUE(prepared) << prepared.error().message;
  auto result = segmentFromSeeds(*prepared, knee->seeds, params);
  ASSERT_TRUE(result) << result.error().message;
  const LabelledVolume& out = result->labels;
  ASSERT_EQ(out.table.labels.size(), knee->truth.table.labels.size());
  for (const LabelInfo& truth : knee->truth.table.labels) {
    const LabelInfo* mine = out.table.findByName(truth.name);
    ASSERT_NE(mine, nullptr) << truth.name;
    const double dice = test::dice(out.image, mine->value, knee->truth.image, truth.value);
    RecordProperty("dice_" + truth.name, std::to_string(dice));
    std::printf("%s: Dice %.4f\n", truth.name.c_str(), dice);
    EXPECT_GE(dice, 0.95) << truth.name;
  }

  auto meshes = mesh::meshBones(out, mesh::BoneMeshParams{});
  ASSERT_TRUE(meshes) << meshes.error().message;
  for (const TriangleMesh& m : meshes->meshes) {
    const mesh::MeshMetrics metrics = mesh::measure(m);
    EXPECT_TRUE(metrics.watertight()) << m.name;
    EXPECT_EQ(metrics.components, 1) << m.name;
    EXPECT_GT(metrics.volume_ml, 0) << m.name;
  }
}

}  // namespace
}  // namespace osteon::segmentation
