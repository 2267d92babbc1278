// A real 3 mm abdominal CT with reference labels (../shared/data/
// ct-abdomen-3mm-reference-labels, TotalSegmentator's regression reference; see
// its README, LICENSE and CITATION): dim vertebral bodies, ribs one or two
// voxels thick. Default parameters throughout.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

#include "evaluation/ReferenceCase.h"
#include "segmentation/Segmenter.h"
#include "support/SharedData.h"

namespace osteon::segmentation {
namespace {

using evaluation::dice;
using Reference = evaluation::ReferenceCase;

Reference readReference(const std::filesystem::path& folder) {
  auto r = evaluation::readReferenceCase(folder);
  EXPECT_TRUE(r.ok()) << r.error().message;
  return r ? std::move(*r) : Reference{};
}

SegmentationResult segment(const Reference& r, const std::vector<BoneSeeds>* seeds) {
  const SegmentationParams params;  // the defaults
  auto prepared = prepareCt(r.ct, params);
  EXPECT_TRUE(prepared.ok());
  auto result = seeds ? segmentFromSeeds(*prepared, *seeds, params) : segmentAutomatically(*prepared, params);
  EXPECT_TRUE(result.ok()) << result.error().message;
  return std::move(*result);
}

const char* const kVertebrae[] = {"vertebrae_L2", "vertebrae_L1", "vertebrae_T12"};

TEST(ReferenceCtSegmentation, InteriorSeedsFindTheDimVertebraeAndTheRibs) {
  OSTEON_REQUIRE_REFERENCE_CT(folder);
  const Reference r = readReference(folder);
  const SegmentationResult result = segment(r, &r.interior_seeds);
  // The fixed 500 HU finds no bone at these seeds; the scan's own thresholds do.
  ASSERT_FALSE(result.notes.empty());
  EXPECT_NE(result.notes.front().find("the scan's own"), std::string::npos) << result.notes.front();
  EXPECT_LT(result.bone_hu.lower, 200);
  for (const char* name : kVertebrae) {
    const LabelInfo* mine = result.labels.table.findByName(name);
    ASSERT_NE(mine, nullptr) << name;
    const double d = dice(result.labels.image, mine->value, r.labels, r.value.at(name));
    std::printf("%s: Dice %.3f\n", name, d);
    RecordProperty(std::string("dice_") + name, std::to_string(d));
    EXPECT_GE(d, 0.80) << name;
  }
  double rib_sum = 0;
  int ribs = 0;
  for (const auto& [name, value] : r.value) {
    if (name.rfind("rib_", 0) != 0) continue;
    const LabelInfo* mine = result.labels.table.findByName(name);
    ASSERT_NE(mine, nullptr) << name;
    rib_sum += dice(result.labels.image, mine->value, r.labels, value);
    ++ribs;
  }
  const double rib_mean = rib_sum / ribs;
  std::printf("ribs: mean Dice %.3f over %d\n", rib_mean, ribs);
  RecordProperty("dice_ribs_mean", std::to_string(rib_mean));
  EXPECT_GE(rib_mean, 0.60);
  const double wrong = evaluation::nonBoneShare(r, result.labels.image);
  std::printf("labelled voxels in non-bone structures: %.2f %%\n", 100 * wrong);
  RecordProperty("non_bone_percent", std::to_string(100 * wrong));
  EXPECT_LT(wrong, 0.02) << "costal cartilage grows from the rib ends unless bone stays near bright bone";
}

TEST(ReferenceCtSegmentation, AutomaticSeedsGiveTheThreeVertebraeLabelsOfTheirOwn) {
  OSTEON_REQUIRE_REFERENCE_CT(folder);
  const Reference r = readReference(folder);
  const SegmentationResult result = segment(r, nullptr);
  std::vector<uint8_t> matched;
  for (const char* name : kVertebrae) {
    double best = 0;
    uint8_t best_label = 0;
    for (const LabelInfo& mine : result.labels.table.labels) {
      const double d = dice(result.labels.image, mine.value, r.labels, r.value.at(name));
      if (d > best) best = d, best_label = mine.value;
    }
    std::printf("%s: best automatic label %d, Dice %.3f\n", name, int(best_label), best);
    RecordProperty(std::string("auto_dice_") + name, std::to_string(best));
    EXPECT_GE(best, 0.70) << name;
    EXPECT_EQ(std::count(matched.begin(), matched.end(), best_label), 0) << name << " shares a label";
    matched.push_back(best_label);
  }
}

}  // namespace
}  // namespace osteon::segmentation
