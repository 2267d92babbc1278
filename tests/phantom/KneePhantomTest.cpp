// The synthetic knee: shapes and statistics a CT segmentation will meet, checked
// against the phantom's own tissue map and truth (no stored checksums).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

#include "formats/MarkupsJson.h"
#include "io/LabelVolumeIO.h"
#include "io/VolumeIO.h"
#include "phantom/KneePhantom.h"
#include "support/TempDir.h"
#include "support/VolumeChecks.h"

namespace osteon::phantom {
namespace {

// One default-size phantom shared by the tests of this file (it takes seconds).
const KneePhantom& defaultPhantom() {
  static const KneePhantom phantom = [] {
    auto made = makeKneePhantom(PhantomParams{});
    if (!made) throw std::runtime_error(made.error().message);
    return std::move(*made);
  }();
  return phantom;
}

// Robust statistics: the blur mixes values across tissue borders, so the median
// and the median absolute deviation describe a tissue better than mean and sd.
struct Stats {
  double median = 0, sd = 0;  // sd estimated as 1.4826 × MAD
  int64_t count = 0;
};

Stats huStats(const KneePhantom& p, Tissue tissue) {
  std::vector<double> values;
  for (size_t i = 0; i < p.ct.voxels.size(); ++i)
    if (p.tissue.voxels[i] == static_cast<uint8_t>(tissue)) values.push_back(p.ct.voxels[i]);
  Stats s;
  s.count = static_cast<int64_t>(values.size());
  if (values.empty()) return s;
  auto median = [](std::vector<double> v) {
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v[v.size() / 2];
  };
  s.median = median(values);
  for (double& v : values) v = std::abs(v - s.median);
  s.sd = 1.4826 * median(values);
  return s;
}

TEST(KneePhantom, DefaultGeometryIsThePapersKneeCt) {
  const VolumeGeometry g = defaultPhantom().ct.geometry;
  EXPECT_EQ(g.size, (Index3{512, 512, 156}));
  EXPECT_NEAR(g.spacing_mm[2], 0.675, 1e-9);
  EXPECT_NEAR(g.spacing_mm[0] * 512, 180.0, 1e-6);
  EXPECT_EQ(defaultPhantom().truth.image.geometry.size, g.size);
}

TEST(KneePhantom, TruthNamesFourBonesWithDistinctColours) {
  const LabelTable& t = defaultPhantom().truth.table;
  ASSERT_EQ(t.labels.size(), 4u);
  const std::vector<std::string> names = {"femur", "tibia", "fibula", "patella"};
  for (size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(t.labels[i].name, names[i]);
    EXPECT_EQ(t.labels[i].value, i + 1);
    for (size_t j = 0; j < i; ++j) EXPECT_NE(t.labels[i].color, t.labels[j].color);
  }
}

TEST(KneePhantom, BoneVolumesAreAnatomicallyPlausible) {
  const KneePhantom& p = defaultPhantom();
  const auto counts = countLabels(p.truth.image);
  const double ml = p.truth.image.geometry.voxelVolumeMm3() / 1000.0;
  // Within the 105 mm of the scan: distal femur and proximal tibia dominate,
  // the patella is a few tens of mL at most, the fibula head and neck smallest.
  EXPECT_GT(counts[1] * ml, 50.0);
  EXPECT_LT(counts[1] * ml, 200.0);
  EXPECT_GT(counts[2] * ml, 40.0);
  EXPECT_LT(counts[2] * ml, 200.0);
  EXPECT_GT(counts[3] * ml, 2.0);
  EXPECT_LT(counts[3] * ml, 20.0);
  EXPECT_GT(counts[4] * ml, 5.0);
  EXPECT_LT(counts[4] * ml, 30.0);
}

TEST(KneePhantom, EveryBoneIsOneComponentWithCortexAndPorousInterior) {
  const KneePhantom& p = defaultPhantom();
  for (uint8_t b = 1; b <= 4; ++b)
    EXPECT_EQ(test::countComponents(p.truth.image, [b](uint8_t v) { return v == b; }), 1) << "label " << int(b);

  const Stats cortical = huStats(p, Tissue::Cortical);
  const Stats trabecular = huStats(p, Tissue::Trabecular);
  EXPECT_GT(cortical.median, 1000);
  EXPECT_LT(cortical.median, 1900);
  EXPECT_GT(trabecular.median, 100);
  EXPECT_LT(trabecular.median, 400);
  // The porous texture crosses typical bone thresholds: a 250 HU threshold keeps
  // some of the trabecular bone and loses some.
  int64_t above = 0, total = 0;
  for (size_t i = 0; i < p.ct.voxels.size(); ++i)
    if (p.tissue.voxels[i] == static_cast<uint8_t>(Tissue::Trabecular)) {
      ++total;
      above += p.ct.voxels[i] >= 250;
    }
  const double fraction = double(above) / total;
  EXPECT_GT(fraction, 0.15);
  EXPECT_LT(fraction, 0.85);
}

TEST(KneePhantom, CorticalShellIsOneToThreeMillimetresThick) {
  // Along a ray from the femoral shaft's axis outward, at the top of the scan.
  const KneePhantom& p = defaultPhantom();
  const VolumeGeometry& g = p.ct.geometry;
  const int64_t k = g.size[2] - 3, j = g.size[1] / 2 + 6;  // y ≈ +2 mm, the shaft axis
  int64_t cortical = 0;
  for (int64_t i = g.size[0] / 2; i < g.size[0]; ++i)
    cortical += p.tissue.at(i, j, k) == static_cast<uint8_t>(Tissue::Cortical);
  const double thickness = cortical * g.spacing_mm[0];
  EXPECT_GE(thickness, 1.0);
  EXPECT_LE(thickness, 3.2);
}

TEST(KneePhantom, SoftTissueAirAndTableHaveCtValues) {
  const KneePhantom& p = defaultPhantom();
  EXPECT_NEAR(huStats(p, Tissue::Muscle).median, 50, 10);
  EXPECT_NEAR(huStats(p, Tissue::Fat).median, -100, 15);
  EXPECT_LT(huStats(p, Tissue::Air).median, -950);
  const Stats table = huStats(p, Tissue::Table);
  EXPECT_GT(table.count, 1000);
  EXPECT_GT(table.median, 300);
  EXPECT_LT(table.median, 600);
  // Noise: the spread inside muscle is the configured sigma (texture adds a little).
  EXPECT_NEAR(huStats(p, Tissue::Muscle).sd, 30, 5);
}

TEST(KneePhantom, JointSpacesHaveTheirWidths) {
  const KneePhantom& p = defaultPhantom();
  const double voxel = p.ct.geometry.spacing_mm[0];
  // Voxel-centre distances: the tissue gap is about one voxel less.
  const double femur_tibia = test::minimumGapMm(p.truth.image, 1, 2) - voxel;
  const double femur_patella = test::minimumGapMm(p.truth.image, 1, 4) - voxel;
  const double tibia_fibula = test::minimumGapMm(p.truth.image, 2, 3) - voxel;
  EXPECT_GE(femur_tibia, 2.0);
  EXPECT_LE(femur_tibia, 5.0);
  EXPECT_GE(femur_patella, 2.0);
  EXPECT_LE(femur_patella, 5.0);
  EXPECT_GT(tibia_fibula, 0.3);
  EXPECT_LT(tibia_fibula, 1.6);
  RecordProperty("femur_tibia_gap_mm", std::to_string(femur_tibia));
  RecordProperty("tibia_fibula_gap_mm", std::to_string(tibia_fibula));
}

// 6-connected components of CT voxels at or above `threshold` HU.
std::vector<int32_t> thresholdComponents(const CtVolume& ct, int threshold, int32_t& count) {
  std::vector<bool> mask(ct.voxels.size());
  for (size_t i = 0; i < mask.size(); ++i) mask[i] = ct.voxels[i] >= threshold;
  return test::labelComponents(ct.geometry, mask, count);
}

// The component id most voxels of `label` fall in.
int32_t dominantComponent(const std::vector<int32_t>& ids, const LabelImage& labels, uint8_t label) {
  std::map<int32_t, int64_t> votes;
  for (size_t i = 0; i < ids.size(); ++i)
    if (labels.voxels[i] == label && ids[i]) ++votes[ids[i]];
  return std::max_element(votes.begin(), votes.end(), [](auto& a, auto& b) { return a.second < b.second; })->first;
}

TEST(KneePhantom, PlainThresholdJoinsTibiaAndFibulaButNotTheOtherBones) {
  const KneePhantom& p = defaultPhantom();
  int32_t count = 0;
  const std::vector<int32_t> ids = thresholdComponents(p.ct, 200, count);
  const int32_t tibia = dominantComponent(ids, p.truth.image, 2);
  EXPECT_EQ(dominantComponent(ids, p.truth.image, 3), tibia) << "the ≈1 mm tibiofibular joint is bridged";
  EXPECT_NE(dominantComponent(ids, p.truth.image, 1), tibia);
  EXPECT_NE(dominantComponent(ids, p.truth.image, 4), dominantComponent(ids, p.truth.image, 1));
}

TEST(KneePhantom, TableIsSeparateFromTheLeg) {
  const KneePhantom& p = defaultPhantom();
  std::vector<bool> body(p.ct.voxels.size());
  for (size_t i = 0; i < body.size(); ++i) body[i] = p.ct.voxels[i] > -400;  // everything denser than air
  int32_t count = 0;
  const std::vector<int32_t> ids = test::labelComponents(p.ct.geometry, body, count);
  std::map<int32_t, int64_t> table_ids;
  int32_t leg = 0;
  for (size_t i = 0; i < ids.size(); ++i) {
    if (p.tissue.voxels[i] == static_cast<uint8_t>(Tissue::Table) && ids[i]) ++table_ids[ids[i]];
    if (p.tissue.voxels[i] == static_cast<uint8_t>(Tissue::Muscle)) leg = ids[i];
  }
  ASSERT_FALSE(table_ids.empty());
  EXPECT_EQ(table_ids.count(leg), 0u);
}

TEST(KneePhantom, SpecksAreBrightIsolatedAndAwayFromBone) {
  const KneePhantom& p = defaultPhantom();
  ASSERT_EQ(p.speck_centres_lps_mm.size(), 8u);
  int32_t count = 0;
  const std::vector<int32_t> ids = thresholdComponents(p.ct, 400, count);
  std::vector<int32_t> bone_components;
  for (uint8_t b = 1; b <= 4; ++b) bone_components.push_back(dominantComponent(ids, p.truth.image, b));
  for (const Vec3& c : p.speck_centres_lps_mm) {
    const Index3 v = nearestVoxel(p.ct.geometry, c);
    EXPECT_GE(p.ct.at(v[0], v[1], v[2]), 700) << "a speck stays above the bone threshold after blurring";
    EXPECT_EQ(p.truth.image.at(v[0], v[1], v[2]), 0) << "specks are not bone";
    const int32_t id = ids[static_cast<size_t>(p.ct.geometry.offset(v[0], v[1], v[2]))];
    for (int32_t bone : bone_components) EXPECT_NE(id, bone);
  }
}

TEST(KneePhantom, SeedsSitInTheCortexOfTheirBone) {
  const KneePhantom& p = defaultPhantom();
  ASSERT_EQ(p.seeds.size(), 4u);
  for (size_t b = 0; b < 4; ++b) {
    EXPECT_EQ(p.seeds[b].name, p.truth.table.labels[b].name);
    EXPECT_EQ(p.seeds[b].points_lps_mm.size(), 3u);
    for (const Vec3& s : p.seeds[b].points_lps_mm) {
      const Index3 v = nearestVoxel(p.ct.geometry, s);
      EXPECT_EQ(p.truth.image.at(v[0], v[1], v[2]), b + 1);
      EXPECT_GE(p.ct.at(v[0], v[1], v[2]), 700) << p.seeds[b].name;
    }
  }
}

TEST(KneePhantom, SameSeedSameVolumeOtherSeedOtherNoise) {
  PhantomParams small;
  small.size = {96, 96, 32};
  auto a = makeKneePhantom(small), b = makeKneePhantom(small);
  small.seed = 2;
  auto c = makeKneePhantom(small);
  ASSERT_TRUE(a && b && c);
  EXPECT_EQ(a->ct.voxels, b->ct.voxels);
  EXPECT_EQ(a->truth.image.voxels, b->truth.image.voxels);
  EXPECT_EQ(a->seeds[0].points_lps_mm, b->seeds[0].points_lps_mm);
  EXPECT_NE(a->ct.voxels, c->ct.voxels);
  EXPECT_EQ(a->truth.image.voxels, c->truth.image.voxels) << "the anatomy does not depend on the seed";
}

TEST(KneePhantom, SmallerSizesKeepTheFieldOfViewAndTheAnatomy) {
  PhantomParams small;
  small.size = {128, 128, 40};
  auto p = makeKneePhantom(small);
  ASSERT_TRUE(p);
  EXPECT_NEAR(p->ct.geometry.spacing_mm[0] * 128, 180.0, 1e-6);
  const auto full = countLabels(defaultPhantom().truth.image);
  const auto reduced = countLabels(p->truth.image);
  const double full_ml = defaultPhantom().truth.image.geometry.voxelVolumeMm3() / 1000.0;
  const double small_ml = p->truth.image.geometry.voxelVolumeMm3() / 1000.0;
  EXPECT_NEAR(reduced[1] * small_ml, full[1] * full_ml, 0.05 * full[1] * full_ml);
}

TEST(KneePhantom, InvalidParametersNameTheKey) {
  PhantomParams bad;
  bad.size = {4, 512, 156};
  auto r = makeKneePhantom(bad);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("phantom.size"), std::string::npos);
  bad = {};
  bad.noise_sigma_hu = -1;
  EXPECT_FALSE(makeKneePhantom(bad));
}

TEST(KneePhantom, FilesRoundTripThroughTheReaders) {
  PhantomParams small;
  small.size = {64, 64, 24};
  auto p = makeKneePhantom(small);
  ASSERT_TRUE(p);
  test::TempDir dir;
  ASSERT_TRUE(io::writeCtVolume(p->ct, dir / "knee.nrrd"));
  ASSERT_TRUE(io::writeLabelVolume(p->truth, dir / "knee-truth.seg.nrrd"));
  ASSERT_TRUE(formats::writeSeeds(p->seeds, dir / "knee-seeds.mrk.json"));
  auto ct = io::readCtVolume(dir / "knee.nrrd");
  auto truth = io::readLabelVolume(dir / "knee-truth.seg.nrrd");
  auto seeds = formats::readSeeds(dir / "knee-seeds.mrk.json");
  ASSERT_TRUE(ct && truth && seeds);
  EXPECT_EQ(ct->volume.voxels, p->ct.voxels);
  EXPECT_EQ(truth->image.voxels, p->truth.image.voxels);
  EXPECT_EQ(truth->table.labels[2].name, "fibula");
  ASSERT_EQ(seeds->size(), 4u);
  EXPECT_EQ((*seeds)[3].name, "patella");
}

TEST(KneePhantomVariants, EachChangesWhatItSaysAndNothingElse) {
  PhantomParams small;
  small.size = {128, 128, 40};
  auto plain = makeKneePhantom(small);
  ASSERT_TRUE(plain.ok());
  auto count = [](const KneePhantom& p, Tissue t) {
    return std::count(p.tissue.voxels.begin(), p.tissue.voxels.end(), static_cast<uint8_t>(t));
  };
  PhantomParams thin = small;
  thin.cortex_thickness_scale = 0.4;
  auto thin_cortex = makeKneePhantom(thin);
  ASSERT_TRUE(thin_cortex.ok());
  EXPECT_LT(count(*thin_cortex, Tissue::Cortical), 0.6 * count(*plain, Tissue::Cortical));
  EXPECT_EQ(thin_cortex->truth.image.voxels, plain->truth.image.voxels) << "the bones keep their outline";

  PhantomParams broken = small;
  broken.cortex_gap_fraction = 0.15;
  auto broken_cortex = makeKneePhantom(broken);
  ASSERT_TRUE(broken_cortex.ok());
  const double kept = static_cast<double>(count(*broken_cortex, Tissue::Cortical)) / count(*plain, Tissue::Cortical);
  EXPECT_GT(kept, 0.9);  // value noise below 0.15: about 2 % of the shell, in 1–2 mm patches
  EXPECT_LT(kept, 0.995);

  PhantomParams dim = small;
  dim.cortex_hu_scale = 0.35;
  dim.noise_sigma_hu = 0;
  auto low_dose = makeKneePhantom(dim);
  ASSERT_TRUE(low_dose.ok());
  int max_hu = -1024;
  for (int16_t v : low_dose->ct.voxels) max_hu = std::max<int>(max_hu, v);
  EXPECT_LT(max_hu, 2300) << "only the specks stay bright";

  PhantomParams vessel = small;
  vessel.contrast_vessel = true;
  auto artery = makeKneePhantom(vessel);
  ASSERT_TRUE(artery.ok());
  EXPECT_GT(count(*artery, Tissue::Vessel), 0);
  EXPECT_EQ(count(*plain, Tissue::Vessel), 0);
  // It lies against the femur: some vessel voxel has a femur voxel beside it.
  const VolumeGeometry& g = artery->tissue.geometry;
  bool touches = false;
  for (int64_t k = 0; k < g.size[2] && !touches; ++k)
    for (int64_t j = 1; j + 1 < g.size[1] && !touches; ++j)
      for (int64_t i = 0; i < g.size[0] && !touches; ++i)
        touches = artery->tissue.at(i, j, k) == static_cast<uint8_t>(Tissue::Vessel) &&
                  (artery->truth.image.at(i, j - 1, k) == 1 || artery->truth.image.at(i, j + 1, k) == 1);
  EXPECT_TRUE(touches);
}

}  // namespace
}  // namespace osteon::phantom
