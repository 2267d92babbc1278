// A real 3 mm abdominal CT with reference labels (../shared/data/
// ct-abdomen-3mm-reference-labels, TotalSegmentator's regression reference; see
// its README, LICENSE and CITATION): dim vertebral bodies, ribs one or two
// voxels thick. Default parameters throughout.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

#include "formats/MarkupsJson.h"
#include "io/VolumeIO.h"
#include "segmentation/Segmenter.h"
#include "support/SharedData.h"

namespace osteon::segmentation {
namespace {

struct Reference {
  CtVolume ct;
  Volume<int16_t> labels;            // reference values, as in labels.tsv
  std::map<std::string, int> value;  // by structure name
  std::map<int, bool> is_bone;       // by value
  std::vector<BoneSeeds> interior_seeds;
};

Reference readReference(const std::filesystem::path& folder) {
  Reference r;
  auto ct = io::readCtVolume(folder / "ct.nii.gz");
  EXPECT_TRUE(ct.ok()) << ct.error().message;
  r.ct = std::move(ct->volume);
  auto labels = io::readCtVolume(folder / "reference-labels.nii.gz");
  EXPECT_TRUE(labels.ok()) << labels.error().message;
  r.labels = std::move(labels->volume);
  std::ifstream tsv(folder / "labels.tsv");
  std::string line;
  std::getline(tsv, line);  // header
  while (std::getline(tsv, line)) {
    std::istringstream fields(line);
    int value = 0;
    std::string name, bone;
    fields >> value >> name >> bone;
    r.value[name] = value;
    r.is_bone[value] = bone == "yes";
  }
  auto seeds = formats::readSeeds(folder / "seeds-interior.mrk.json");
  EXPECT_TRUE(seeds.ok()) << seeds.error().message;
  r.interior_seeds = *seeds;
  return r;
}

double dice(const LabelImage& out, uint8_t label, const Volume<int16_t>& reference, int value) {
  int64_t a = 0, b = 0, both = 0;
  for (size_t v = 0; v < out.voxels.size(); ++v) {
    const bool x = out.voxels[v] == label, y = reference.voxels[v] == value;
    a += x, b += y, both += x && y;
  }
  return a + b == 0 ? 0 : 2.0 * static_cast<double>(both) / static_cast<double>(a + b);
}

// Labelled voxels that the reference gives to a structure that is not bone.
double fractionInNonBone(const Reference& r, const LabelImage& out) {
  int64_t labelled = 0, wrong = 0;
  for (size_t v = 0; v < out.voxels.size(); ++v) {
    if (out.voxels[v] == 0) continue;
    ++labelled;
    const int ref = r.labels.voxels[v];
    wrong += ref != 0 && !r.is_bone.at(ref);
  }
  return labelled == 0 ? 1 : static_cast<double>(wrong) / static_cast<double>(labelled);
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
  const double wrong = fractionInNonBone(r, result.labels.image);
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
