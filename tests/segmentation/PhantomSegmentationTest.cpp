// The done-when checks on the default knee phantom (512×512×156), seeded (on the
// cortex and at each bone's deepest point) and automatic, with one leg and with both.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "common/FaceNeighbours.h"
#include "phantom/KneePhantom.h"
#include "segmentation/Segmenter.h"
#include "support/VolumeChecks.h"

namespace osteon::segmentation {
namespace {

using phantom::Tissue;

void expectOnePieceWithoutCavities(const LabelImage& labels, uint8_t label, const std::string& name) {
  const LabelImage crop = test::cropAroundLabel(labels, label);
  EXPECT_EQ(test::countComponents(crop, [](uint8_t v) { return v == 1; }), 1) << name;
  EXPECT_EQ(test::countCavities(crop, 1), 0) << name;
}

// Labelled voxels outside every truth bone must lie within 1.5 mm of one: the
// partial-volume rim (three times the phantom's 0.5 mm blur), where noise can
// also pinch off small pockets that the cavity filling then closes. Soft tissue
// beyond it, the table and the specks stay unlabelled.
void expectNothingLabelledAwayFromBone(const phantom::KneePhantom& ph, const LabelImage& labels) {
  const VolumeGeometry& g = labels.geometry;
  constexpr double kRimMm = 1.5;
  Index3 reach;
  for (int a = 0; a < 3; ++a) reach[a] = static_cast<int64_t>(std::ceil(kRimMm / g.spacing_mm[a]));
  int64_t table = 0, specks = 0, away = 0;
  for (int64_t k = 0; k < g.size[2]; ++k)
    for (int64_t j = 0; j < g.size[1]; ++j)
      for (int64_t i = 0; i < g.size[0]; ++i) {
        if (labels.at(i, j, k) == 0 || ph.truth.image.at(i, j, k) != 0) continue;
        const Tissue t = static_cast<Tissue>(ph.tissue.at(i, j, k));
        table += t == Tissue::Table;
        specks += t == Tissue::Speck;
        bool near_bone = false;
        for (int64_t dk = -reach[2]; dk <= reach[2] && !near_bone; ++dk)
          for (int64_t dj = -reach[1]; dj <= reach[1] && !near_bone; ++dj)
            for (int64_t di = -reach[0]; di <= reach[0] && !near_bone; ++di) {
              const double d2 = std::pow(di * g.spacing_mm[0], 2) + std::pow(dj * g.spacing_mm[1], 2) +
                                std::pow(dk * g.spacing_mm[2], 2);
              near_bone = d2 <= kRimMm * kRimMm && g.contains({i + di, j + dj, k + dk}) &&
                          ph.truth.image.at(i + di, j + dj, k + dk) != 0;
            }
        if (!near_bone && away++ < 5)
          ADD_FAILURE() << "voxel (" << i << ", " << j << ", " << k << ") of tissue " << phantom::tissueName(t)
                        << " is labelled " << int(labels.at(i, j, k)) << " but lies over 1.5 mm from any bone";
      }
  EXPECT_EQ(table, 0);
  EXPECT_EQ(specks, 0);
  EXPECT_EQ(away, 0);
}

struct Fixture {
  phantom::KneePhantom phantom;
  PreparedCt prepared;
};

Fixture makeFixture(const SegmentationParams& params, const phantom::PhantomParams& phantom_params = {}) {
  auto ph = phantom::makeKneePhantom(phantom_params);
  EXPECT_TRUE(ph.ok());
  auto prepared = prepareCt(ph->ct, params);
  EXPECT_TRUE(prepared.ok());
  return {std::move(*ph), std::move(*prepared)};
}

// The fixture of the default parameters, one or both legs, made once per process
// (ctest runs these suites in one process each: tests/CMakeLists.txt, ONE_PROCESS).
const Fixture& sharedFixture(int legs) {
  static std::map<int, Fixture> fixtures;
  auto it = fixtures.find(legs);
  if (it == fixtures.end()) {
    phantom::PhantomParams phantom_params;
    phantom_params.legs = legs;
    it = fixtures.emplace(legs, makeFixture(SegmentationParams{}, phantom_params)).first;
  }
  return it->second;
}

// A bone's Dice, recorded as the test property prefix + bone and printed.
double recordDice(const std::string& prefix, const std::string& bone, double dice) {
  ::testing::Test::RecordProperty(prefix + bone, std::to_string(dice));
  std::printf("%s%s: Dice %.4f\n", prefix.c_str(), bone.c_str(), dice);
  return dice;
}

// Every truth bone is found under its own name, at the Dice the issue asks for,
// whole, and without taking voxels of the other bones.
// The goals are 0.97 (femur, tibia) and 0.95; every bone measures
// 0.995–0.998 since the trim to the local half-maximum, and this floor keeps it.
constexpr double kPlainPhantomMinDice = 0.99;

void expectSeededBonesMatchTruth(const phantom::KneePhantom& phantom, const SegmentationResult& result,
                                 const std::string& property_prefix) {
  const LabelledVolume& out = result.labels;
  ASSERT_EQ(out.table.labels.size(), phantom.truth.table.labels.size());
  for (const LabelInfo& truth : phantom.truth.table.labels) {
    const LabelInfo* mine = out.table.findByName(truth.name);
    ASSERT_NE(mine, nullptr) << truth.name;
    const double dice =
        recordDice(property_prefix, truth.name, test::dice(out.image, mine->value, phantom.truth.image, truth.value));
    EXPECT_GE(dice, kPlainPhantomMinDice) << truth.name;
    int64_t in_truth = 0, other_label = 0;
    for (size_t v = 0; v < out.image.voxels.size(); ++v) {
      if (phantom.truth.image.voxels[v] != truth.value) continue;
      ++in_truth;
      other_label += out.image.voxels[v] != 0 && out.image.voxels[v] != mine->value;
    }
    EXPECT_LT(static_cast<double>(other_label), 0.005 * static_cast<double>(in_truth)) << truth.name;
    expectOnePieceWithoutCavities(out.image, mine->value, truth.name);
  }
  expectNothingLabelledAwayFromBone(phantom, out.image);
}

TEST(PhantomSegmentation, ItsOwnSeedsGiveEveryBoneWithinTolerance) {
  const SegmentationParams params;  // the defaults, as in config/osteon.yaml
  const Fixture& f = sharedFixture(1);
  auto result = segmentFromSeeds(f.prepared, f.phantom.seeds, params);
  ASSERT_TRUE(result.ok()) << result.error().message;
  expectSeededBonesMatchTruth(f.phantom, *result, "dice_");
}

TEST(PhantomSegmentation, OneSeedPerBoneAtItsDeepestPointDoesAsWell) {
  const SegmentationParams params;
  const Fixture& f = sharedFixture(1);
  auto result = segmentFromSeeds(f.prepared, f.phantom.interior_seeds, params);
  ASSERT_TRUE(result.ok()) << result.error().message;
  EXPECT_TRUE(result->warnings.empty());
  // The tibia's deepest point lies in trabecular bone far from any cortex: it is
  // moved onto the cortex around it, and says so.
  bool tibia_moved = false;
  for (const std::string& note : result->notes) tibia_moved |= note.find("bone 'tibia': seed at") == 0;
  EXPECT_TRUE(tibia_moved);
  expectSeededBonesMatchTruth(f.phantom, *result, "interior_dice_");
}

// Each truth bone has its own automatic label at Dice >= min_dice, one piece.
void expectAutomaticBonesMatchTruth(const phantom::KneePhantom& phantom, const SegmentationResult& result,
                                    const std::string& property_prefix, double min_dice = kPlainPhantomMinDice) {
  const LabelledVolume& out = result.labels;
  ASSERT_EQ(out.table.labels.size(), phantom.truth.table.labels.size());
  std::vector<uint8_t> matched;
  for (const LabelInfo& truth : phantom.truth.table.labels) {
    double best = 0;
    uint8_t best_label = 0;
    for (const LabelInfo& mine : out.table.labels) {
      const double d = test::dice(out.image, mine.value, phantom.truth.image, truth.value);
      if (d > best) best = d, best_label = mine.value;
    }
    EXPECT_GE(recordDice(property_prefix, truth.name, best), min_dice) << truth.name;
    EXPECT_EQ(std::count(matched.begin(), matched.end(), best_label), 0) << truth.name << " shares a label";
    matched.push_back(best_label);
    expectOnePieceWithoutCavities(out.image, best_label, truth.name);
  }
  expectNothingLabelledAwayFromBone(phantom, out.image);
}

TEST(PhantomSegmentation, AutomaticSeedsFindExactlyTheFourBones) {
  const SegmentationParams params;
  const Fixture& f = sharedFixture(1);
  auto result = segmentAutomatically(f.prepared, params);
  ASSERT_TRUE(result.ok()) << result.error().message;
  expectAutomaticBonesMatchTruth(f.phantom, *result, "auto_dice_");
}

// Dim cortex and twice the noise: no bone at the fixed thresholds, so the scan's
// own are used, and the four bones are found as on the plain phantom.
TEST(PhantomSegmentation, LowDoseAutomaticSeedsFindTheFourBones) {
  const SegmentationParams params;
  phantom::PhantomParams low_dose;
  low_dose.cortex_hu_scale = 0.35, low_dose.noise_sigma_hu = 60;
  const Fixture f = makeFixture(params, low_dose);
  auto result = segmentAutomatically(f.prepared, params);
  ASSERT_TRUE(result.ok()) << result.error().message;
  EXPECT_TRUE(result->thresholds_from_scan);
  expectAutomaticBonesMatchTruth(f.phantom, *result, "low_dose_auto_dice_", 0.95);
}

// Both knees side by side on one table, the commonest lower-limb CT.
TEST(BothLegsSegmentation, OneSeedPerBoneOnBothKneesGivesAllEightBones) {
  const SegmentationParams params;
  const Fixture& f = sharedFixture(2);
  ASSERT_EQ(f.phantom.interior_seeds.size(), 8u);
  auto result = segmentFromSeeds(f.prepared, f.phantom.interior_seeds, params);
  ASSERT_TRUE(result.ok()) << result.error().message;
  EXPECT_TRUE(result->warnings.empty());
  expectSeededBonesMatchTruth(f.phantom, *result, "both_legs_dice_");
}

TEST(BothLegsSegmentation, AutomaticSeedsFindAllEightBones) {
  const SegmentationParams params;
  const Fixture& f = sharedFixture(2);
  auto result = segmentAutomatically(f.prepared, params);
  ASSERT_TRUE(result.ok()) << result.error().message;
  expectAutomaticBonesMatchTruth(f.phantom, *result, "both_legs_auto_dice_");
}

// Phantom variants: what real scans do to bone, each with one seed per bone at
// its deepest point and default parameters, every bone at Dice 0.95 or more
// (docs/phantom.md: variants); the contrast vessel's ceiling is what this version
// reaches.
struct Variant {
  const char* name;
  phantom::PhantomParams params;
  double min_dice = 0.95;
  double max_vessel_labelled = 0.0;  // share of the artery's voxels
};

Variant variant(const char* name) {
  const phantom::PhantomParams p;
  const std::string n = name;
  Variant v{name, p};
  if (n == "thin-cortex") v.params.cortex_thickness_scale = 0.4;
  if (n == "broken-cortex") v.params.cortex_gap_fraction = 0.15;
  if (n == "low-dose") v.params.cortex_hu_scale = 0.35, v.params.noise_sigma_hu = 60;
  if (n == "contrast-vessel") v.params.contrast_vessel = true, v.max_vessel_labelled = 0.01;
  return v;
}

class PhantomVariants : public testing::TestWithParam<const char*> {};

TEST_P(PhantomVariants, InteriorSeedsStillFindEveryBone) {
  const Variant v = variant(GetParam());
  const SegmentationParams params;
  const Fixture f = makeFixture(params, v.params);
  auto result = segmentFromSeeds(f.prepared, f.phantom.interior_seeds, params);
  ASSERT_TRUE(result.ok()) << result.error().message;
  const LabelledVolume& out = result->labels;
  // Labelled artery voxels, and those of them not face-adjacent to truth bone:
  // the bone's surface voxel is uncertain by one voxel everywhere, the artery's
  // inside is no bone.
  const VolumeGeometry& g = out.image.geometry;
  int64_t vessel = 0, vessel_labelled = 0, vessel_labelled_off_bone = 0;
  for (size_t i = 0; i < out.image.voxels.size(); ++i) {
    if (f.phantom.tissue.voxels[i] != static_cast<uint8_t>(Tissue::Vessel)) continue;
    ++vessel;
    if (out.image.voxels[i] == 0) continue;
    ++vessel_labelled;
    bool beside_bone = false;
    forEachFaceNeighbour(g, static_cast<int64_t>(i), [&](int64_t q, int) {
      beside_bone = beside_bone || f.phantom.truth.image.voxels[static_cast<size_t>(q)] != 0;
    });
    vessel_labelled_off_bone += !beside_bone;
  }
  if (v.params.contrast_vessel) {
    ASSERT_GT(vessel, 0);
    const double share = static_cast<double>(vessel_labelled) / static_cast<double>(vessel);
    std::printf("%s: %.1f %% of the artery labelled\n", v.name, 100 * share);
    RecordProperty("vessel_labelled_percent", std::to_string(100 * share));
    EXPECT_LE(share, v.max_vessel_labelled) << "the artery is no bone";
    EXPECT_EQ(vessel_labelled_off_bone, 0) << "labelled artery voxels away from the bone's surface";
  }
  for (const LabelInfo& truth : f.phantom.truth.table.labels) {
    const LabelInfo* mine = out.table.findByName(truth.name);
    ASSERT_NE(mine, nullptr) << truth.name;
    const double d = test::dice(out.image, mine->value, f.phantom.truth.image, truth.value);
    EXPECT_GE(recordDice(std::string(v.name) + "_dice_", truth.name, d), v.min_dice) << v.name << " " << truth.name;
  }
}

INSTANTIATE_TEST_SUITE_P(Phantom, PhantomVariants,
                         testing::Values("thin-cortex", "broken-cortex", "low-dose", "contrast-vessel"),
                         [](const testing::TestParamInfo<const char*>& param) {
                           std::string n = param.param;
                           n.erase(std::remove(n.begin(), n.end(), '-'), n.end());
                           return n;
                         });

}  // namespace
}  // namespace osteon::segmentation
