// The whole pipeline on small hand-made volumes.
#include "segmentation/Segmenter.h"

#include <gtest/gtest.h>

#include "SyntheticCt.h"
#include "segmentation/SeedSession.h"

namespace osteon::segmentation {
namespace {

using test::distance2d;
using test::makeCt;

// Two bones side by side in 8 slices: cortex (1300 HU) between radius 4 and 7
// around a marrow hole (30 HU), their cortices touching through a 700 HU neck.
CtVolume twoTouchingBones() {
  return makeCt({44, 24, 8}, [](int64_t i, int64_t j, int64_t) {
    const double a = distance2d(i, j, 11, 12), b = distance2d(i, j, 31, 12);
    if (a <= 4 || b <= 4) return 30;
    if (a <= 7 || b <= 7) return 1300;
    if (i >= 18 && i <= 24 && std::abs(j - 12) <= 1) return 700;
    return -50;
  });
}

SegmentationParams plainParams() {
  SegmentationParams p;
  p.smoothing.mode = SmoothingMode::None;
  p.restrict_to_body = false;
  p.thresholds = ThresholdMode::Fixed;  // these small volumes test the stages at fixed thresholds
  p.seed_min_area_mm2 = 2;
  p.auto_min_bone_volume_ml = 0.05;
  return p;
}

void expectTwoFilledBones(const LabelImage& labels, uint8_t left, uint8_t right) {
  for (int64_t k = 0; k < 8; ++k)
    for (int64_t j = 0; j < 24; ++j)
      for (int64_t i = 0; i < 44; ++i) {
        const uint8_t l = labels.at(i, j, k);
        if (distance2d(i, j, 11, 12) <= 7) {
          EXPECT_EQ(l, left) << i << "," << j << "," << k;
        } else if (distance2d(i, j, 31, 12) <= 7) {
          EXPECT_EQ(l, right) << i << "," << j << "," << k;
        } else if (i < 18 || i > 24) {
          EXPECT_EQ(l, 0) << i << "," << j << "," << k;
        }
      }
}

TEST(Segmenter, SeededBonesThatTouchComeOutSeparateAndFilled) {
  const SegmentationParams params = plainParams();
  auto ct = prepareCt(twoTouchingBones(), params);
  ASSERT_TRUE(ct.ok());
  const Rgb red{1, 0, 0};
  auto result = segmentFromSeeds(*ct, {{"left", {{11, 6, 3}}, red}, {"right", {{31, 18, 4}}, std::nullopt}}, params);
  ASSERT_TRUE(result.ok()) << result.error().message;
  const LabelledVolume& labels = result->labels;
  ASSERT_EQ(labels.table.labels.size(), 2u);
  EXPECT_EQ(labels.table.labels[0].name, "left");
  EXPECT_EQ(labels.table.labels[0].color, red);
  EXPECT_EQ(labels.table.labels[1].name, "right");
  EXPECT_EQ(result->touching_groups, 1);
  expectTwoFilledBones(labels.image, 1, 2);
  ASSERT_EQ(result->bones.size(), 2u);
  EXPECT_EQ(result->bones[0].slices, 8);
  EXPECT_EQ(result->bones[0].first_slice, 0);
  EXPECT_EQ(result->bones[0].last_slice, 7);
  EXPECT_NEAR(result->bones[0].min_lps_mm[0], 4, 1e-9);
  EXPECT_NEAR(result->bones[0].volume_ml, static_cast<double>(result->bones[0].voxels) / 1000.0, 1e-12);
}

TEST(Segmenter, AutomaticSeedsFindBothTouchingBones) {
  const SegmentationParams params = plainParams();
  auto ct = prepareCt(twoTouchingBones(), params);
  ASSERT_TRUE(ct.ok());
  auto result = segmentAutomatically(*ct, params);
  ASSERT_TRUE(result.ok()) << result.error().message;
  ASSERT_EQ(result->labels.table.labels.size(), 2u);
  EXPECT_EQ(result->labels.table.labels[0].name, "bone-1");
  EXPECT_EQ(result->split_groups, 1);
  // Both bones are the same size; whichever is bone-1, each is whole and filled.
  const uint8_t left = result->labels.image.at(11, 12, 3);
  ASSERT_NE(left, 0);
  expectTwoFilledBones(result->labels.image, left, left == 1 ? 2 : 1);
}

TEST(Segmenter, WithoutSplittingAutomaticSeedsMergeTouchingBones) {
  SegmentationParams params = plainParams();
  params.auto_split_max_hu = params.cortical_hu.lower;  // never split by threshold
  params.touching_core_depth_mm = 0;                    // nor at thin contacts
  auto ct = prepareCt(twoTouchingBones(), params);
  ASSERT_TRUE(ct.ok());
  auto result = segmentAutomatically(*ct, params);
  ASSERT_TRUE(result.ok());
  EXPECT_EQ(result->labels.table.labels.size(), 1u);
}

TEST(Segmenter, SeedNearBoneSnapsOntoIt) {
  const SegmentationParams params = plainParams();
  auto ct = prepareCt(twoTouchingBones(), params);
  ASSERT_TRUE(ct.ok());
  // (11, 8.6) lies in voxel (11, 9), 2 mm from the cortex voxel (11, 7): it snaps.
  auto near = segmentFromSeeds(*ct, {{"left", {{11, 8.6, 3}}, std::nullopt}}, params);
  ASSERT_TRUE(near.ok()) << near.error().message;
  EXPECT_TRUE(near->warnings.empty());
  EXPECT_TRUE(near->notes.empty());
  EXPECT_EQ(near->labels.image.at(11, 12, 3), 1);
  auto outside = segmentFromSeeds(*ct, {{"left", {{11, 12, 30}}, std::nullopt}}, params);
  ASSERT_FALSE(outside.ok());
  EXPECT_EQ(outside.error().kind, ErrorKind::BadInput);
  EXPECT_NE(outside.error().message.find("outside the CT volume"), std::string::npos);
}

TEST(Segmenter, SeedInTheMarrowGrowsTheBoneAroundIt) {
  const SegmentationParams params = plainParams();
  auto ct = prepareCt(twoTouchingBones(), params);
  ASSERT_TRUE(ct.ok());
  // The very centre of each bone: marrow at 30 HU, 4 mm from the cortex, beyond
  // the snap distance. Each is inside its bone's cortex, so each grows its bone.
  auto result =
      segmentFromSeeds(*ct, {{"left", {{11, 12, 3}}, std::nullopt}, {"right", {{31, 12, 5}}, std::nullopt}}, params);
  ASSERT_TRUE(result.ok()) << result.error().message;
  expectTwoFilledBones(result->labels.image, 1, 2);
  ASSERT_EQ(result->notes.size(), 2u);
  EXPECT_NE(result->notes[0].find("bone 'left': seed at (11.0, 12.0, 3.0) mm lies inside the bone (30 HU)"),
            std::string::npos)
      << result->notes[0];
  EXPECT_NE(
      result->notes[0].find("grown from 16 points of its cortex, the nearest 4.2 mm away at (14.0, 15.0, 3.0) mm"),
      std::string::npos)
      << result->notes[0];
}

TEST(Segmenter, SeedOutsideEveryBoneIsRefusedSayingWhatIsThere) {
  const SegmentationParams params = plainParams();
  auto ct = prepareCt(twoTouchingBones(), params);
  ASSERT_TRUE(ct.ok());
  // (40, 3): soft tissue at -50 HU, 6.4 mm from the right bone's cortex; most rays
  // from it leave the volume without meeting bone.
  auto far = segmentFromSeeds(*ct, {{"left", {{40, 3, 3}}, std::nullopt}}, params);
  ASSERT_FALSE(far.ok());
  EXPECT_EQ(far.error().kind, ErrorKind::BadInput);
  const std::string& m = far.error().message;
  EXPECT_NE(m.find("bone 'left': its seed at (40.0, 3.0, 3.0) mm is not in or on a bone: -50 HU there after "
                   "smoothing, the nearest bone (500..3071 HU) 6.4 mm away"),
            std::string::npos)
      << m;
  EXPECT_NE(m.find("of 16 rays met bone"), std::string::npos) << m;
  // With a second seed that is on bone, the first is ignored with a warning.
  auto mixed = segmentFromSeeds(*ct, {{"left", {{40, 3, 3}, {11, 6, 3}}, std::nullopt}}, params);
  ASSERT_TRUE(mixed.ok()) << mixed.error().message;
  ASSERT_EQ(mixed->warnings.size(), 1u);
  EXPECT_NE(mixed->warnings[0].find("ignored: -50 HU there"), std::string::npos) << mixed->warnings[0];
}

TEST(Segmenter, SeedOutsideTheBodyMaskIsGrownNotDropped) {
  // A small limb (a disc of radius 5: too small to count as body) with its own
  // bone beside a large body: the mask leaves it out, the user's seed brings it in.
  const CtVolume volume = makeCt({60, 40, 4}, [](int64_t i, int64_t j, int64_t) {
    const double trunk = distance2d(i, j, 18, 20), limb = distance2d(i, j, 50, 20);
    if (limb <= 2.5) return 1200;
    if (limb <= 5) return 40;
    if (trunk <= 3) return 1200;
    if (trunk <= 15) return 40;
    return -1000;
  });
  SegmentationParams params = plainParams();
  params.restrict_to_body = true;
  auto ct = prepareCt(volume, params);
  ASSERT_TRUE(ct.ok());
  ASSERT_EQ(ct->body->at(50, 20, 1), 0);
  auto result = segmentFromSeeds(*ct, {{"limb", {{50, 20, 1}}, std::nullopt}}, params);
  ASSERT_TRUE(result.ok()) << result.error().message;
  ASSERT_EQ(result->warnings.size(), 1u);
  EXPECT_NE(result->warnings[0].find("lies outside the body mask"), std::string::npos) << result->warnings[0];
  EXPECT_EQ(result->labels.image.at(50, 20, 2), 1);
  EXPECT_EQ(result->labels.image.at(18, 20, 2), 0);
}

TEST(Segmenter, DimBoneTheFixedThresholdsMissIsFoundWithTheScansOwn) {
  // A low-dose bone: cortex at 260 HU around a 120 HU interior, in 40 HU tissue.
  const CtVolume volume = makeCt({40, 40, 6}, [](int64_t i, int64_t j, int64_t k) {
    const double r = distance2d(i, j, 20, 20);
    if (r <= 4) return 120;
    if (r <= 7) return 260;
    if (r <= 18) return 40 + static_cast<int>((i + 2 * j + 3 * k) % 9) - 4;
    return -1000;
  });
  SegmentationParams params = plainParams();
  params.thresholds = ThresholdMode::Automatic;
  auto ct = prepareCt(volume, params);
  ASSERT_TRUE(ct.ok());
  ASSERT_TRUE(ct->thresholds.has_value());
  auto result = segmentFromSeeds(*ct, {{"dim", {{20, 20, 3}}, std::nullopt}}, params);
  ASSERT_TRUE(result.ok()) << result.error().message;
  ASSERT_FALSE(result->notes.empty());
  EXPECT_NE(result->notes.front().find("the scan's own"), std::string::npos) << result->notes.front();
  EXPECT_EQ(result->bone_hu.lower, ct->thresholds->bone_lower_hu);
  EXPECT_EQ(result->labels.image.at(20, 20, 3), 1);  // the interior, filled
  EXPECT_EQ(result->labels.image.at(20, 26, 3), 1);  // the cortex
  EXPECT_EQ(result->labels.image.at(20, 30, 3), 0);  // soft tissue
  auto automatic = segmentAutomatically(*ct, params);
  ASSERT_TRUE(automatic.ok()) << automatic.error().message;
  EXPECT_EQ(automatic->labels.table.labels.size(), 1u);
  // Fixed thresholds: the seed is refused, naming the 500 HU it was looked for at.
  params.thresholds = ThresholdMode::Fixed;
  auto fixed = segmentFromSeeds(*ct, {{"dim", {{20, 20, 3}}, std::nullopt}}, params);
  ASSERT_FALSE(fixed.ok());
  EXPECT_NE(fixed.error().message.find("(500..3071 HU)"), std::string::npos) << fixed.error().message;
}

TEST(Segmenter, RejectsBadParameters) {
  SegmentationParams params = plainParams();
  params.bone_hu = {900, 400};
  auto ct = prepareCt(twoTouchingBones(), params);
  ASSERT_FALSE(ct.ok());
  EXPECT_NE(ct.error().message.find("segmentation.bone_lower_hu"), std::string::npos);
  params = plainParams();
  params.propagation_window = 4;
  EXPECT_FALSE(validate(params).ok());
}

TEST(SeedSession, CandidatesAcceptedDiscardedAndAssignedToBones) {
  const SegmentationParams params = plainParams();
  auto ct = prepareCt(twoTouchingBones(), params);
  ASSERT_TRUE(ct.ok());
  SeedSession session(*ct, params);
  auto slice3 = session.candidatesInSlice(3);
  ASSERT_TRUE(slice3.ok());
  ASSERT_EQ(slice3->size(), 1u);  // both cortices and the neck are one cortical region in a slice
  auto slice5 = session.candidatesInSlice(5);
  ASSERT_TRUE(slice5.ok());
  ASSERT_EQ(slice5->size(), 1u);
  EXPECT_NE((*slice3)[0], (*slice5)[0]);
  EXPECT_EQ(session.candidatesInSlice(3)->front(), (*slice3)[0]);  // ids are stable
  EXPECT_FALSE(session.candidatesInSlice(8).ok());

  ASSERT_TRUE(session.accept((*slice3)[0], "tibia").ok());
  ASSERT_TRUE(session.accept((*slice5)[0], "tibia").ok());
  EXPECT_EQ(session.acceptedBones().size(), 1u);
  EXPECT_EQ(session.acceptedBones()[0].points_lps_mm.size(), 2u);
  ASSERT_TRUE(session.assign((*slice5)[0], "fibula").ok());
  ASSERT_EQ(session.acceptedBones().size(), 2u);
  EXPECT_EQ(session.acceptedBones()[1].name, "fibula");
  ASSERT_TRUE(session.discard((*slice3)[0]).ok());
  ASSERT_EQ(session.acceptedBones().size(), 1u);
  EXPECT_EQ(session.seed((*slice3)[0])->state, SeedState::Discarded);
  EXPECT_FALSE(session.accept(999, "x").ok());
  EXPECT_FALSE(session.accept((*slice3)[0], "").ok());

  auto result = segmentFromSeeds(*ct, session.acceptedBones(), params);
  ASSERT_TRUE(result.ok()) << result.error().message;
  EXPECT_EQ(result->labels.table.labels[0].name, "fibula");
}

TEST(SeedSession, EveryChangeIsOneNamedUndoStep) {
  const SegmentationParams params = plainParams();
  auto ct = prepareCt(twoTouchingBones(), params);
  ASSERT_TRUE(ct.ok());
  SeedSession session(*ct, params);
  const size_t found = session.addCandidates(findAllSeeds(*ct, params));
  ASSERT_EQ(found, 8u);  // one cortical region per slice
  EXPECT_EQ(session.nextUndo(), std::optional<std::string>("find seeds: 8 candidates"));
  EXPECT_EQ(session.candidatesInSlice(3)->size(), 1u);  // searched already: no second search
  EXPECT_EQ(session.ids().size(), 8u);

  // The seeds of slices 0..3 into "left" (the box), slice 5's discarded, one added in the right bone.
  const auto box = session.inBox({-1, -1, -0.5}, {50, 30, 3.5});
  ASSERT_EQ(box.size(), 4u);
  ASSERT_TRUE(session.accept(box, "left"));
  ASSERT_TRUE(session.discard(session.inSlice(5)));
  auto added = session.addSeed({31, 12, 6}, "right");
  ASSERT_TRUE(added);
  EXPECT_EQ(session.historyNames(), (std::vector<std::string>{"find seeds: 8 candidates", "accept 4 seeds into left",
                                                              "discard 1 seed", "add a seed to right"}));
  ASSERT_EQ(session.acceptedBones().size(), 2u);
  EXPECT_EQ(session.acceptedBones()[0].points_lps_mm.size(), 4u);

  ASSERT_TRUE(session.undo());  // the added seed goes
  EXPECT_EQ(session.acceptedBones().size(), 1u);
  EXPECT_FALSE(session.seed(*added));
  ASSERT_TRUE(session.undo());  // slice 5's seed is a candidate again
  EXPECT_EQ(session.seed(session.inSlice(5)[0])->state, SeedState::Candidate);
  ASSERT_TRUE(session.redo());
  EXPECT_EQ(session.seed(session.inSlice(5)[0])->state, SeedState::Discarded);
  EXPECT_EQ(session.redoCount(), 1u);

  ASSERT_TRUE(session.move(box[0], {11, 5.5, 0}));
  EXPECT_EQ(session.redoCount(), 0u);  // a new step forgets what could be redone
  EXPECT_EQ(session.seed(box[0])->seed.voxel, (Index3{11, 6, 0}));
  ASSERT_TRUE(session.remove({box[1]}));
  EXPECT_FALSE(session.seed(box[1]));
  EXPECT_FALSE(session.accept({box[1]}, "left"));                    // a deleted seed is refused, nothing changes
  const Vec3 at = session.seed(session.inSlice(2)[0])->seed.lps_mm;  // 1 mm from its slice's neighbours
  EXPECT_EQ(session.near(at, 0.6), session.inSlice(2));
  EXPECT_EQ(session.near(at, 1.1).size(), 2u);  // slices 2 and 3: slice 1's seed was deleted
}

TEST(SeedSession, SavedListsReopenWithTheSameSeedsAndStates) {
  const SegmentationParams params = plainParams();
  auto ct = prepareCt(twoTouchingBones(), params);
  ASSERT_TRUE(ct.ok());
  SeedSession session(*ct, params);
  session.addCandidates(findAllSeeds(*ct, params));
  ASSERT_TRUE(session.accept(session.inSlice(1), "left"));
  ASSERT_TRUE(session.discard(session.inSlice(2)));
  const std::vector<BoneSeeds> lists = session.allAsLists();
  ASSERT_EQ(lists.size(), 3u);  // left, candidates, discarded
  EXPECT_EQ(lists[1].name, "candidates");
  EXPECT_EQ(lists[1].points_lps_mm.size(), 6u);

  SeedSession reopened(*ct, params);
  ASSERT_TRUE(reopened.load(lists));
  ASSERT_EQ(reopened.ids().size(), 8u);
  for (size_t id : reopened.ids()) {
    const auto seed = *reopened.seed(id);
    const auto same = session.near(seed.seed.lps_mm, 1e-9);
    ASSERT_EQ(same.size(), 1u);
    EXPECT_EQ(session.seed(same[0])->state, seed.state);
    EXPECT_EQ(session.seed(same[0])->bone, seed.bone);
  }
  auto result = segmentFromSeeds(*ct, lists, params);  // candidates and discarded ones are no seeds
  ASSERT_TRUE(result.ok()) << result.error().message;
  ASSERT_EQ(result->labels.table.labels.size(), 1u);
  EXPECT_EQ(result->labels.table.labels[0].name, "left");
}

}  // namespace
}  // namespace osteon::segmentation
