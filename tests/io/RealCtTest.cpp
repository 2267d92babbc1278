// The real CT series in ../shared/data. Fails (not skips) under CI when missing.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>

#include "io/VolumeIO.h"
#include "support/SharedData.h"
#include "support/SyntheticDicom.h"
#include "support/TempDir.h"

namespace osteon::io {
namespace {

TEST(RealCt, ReadsAs512x512x134WithHounsfieldUnitsInPositionOrder) {
  OSTEON_REQUIRE_REAL_CT(folder);
  auto r = readCtVolume(folder);
  ASSERT_TRUE(r) << r.error().message;
  const VolumeGeometry& g = r->volume.geometry;
  EXPECT_EQ(g.size, (Index3{512, 512, 134}));
  EXPECT_NEAR(g.spacing_mm[0], 1.074, 0.01);
  EXPECT_NEAR(g.spacing_mm[1], 1.074, 0.01);
  EXPECT_NEAR(g.spacing_mm[2], 3.0, 0.01);
  const auto [lo, hi] = std::minmax_element(r->volume.voxels.begin(), r->volume.voxels.end());
  EXPECT_GE(*lo, -1100);
  EXPECT_LE(*lo, -900);
  EXPECT_GE(*hi, 1500);
  EXPECT_LE(*hi, 3100);
  EXPECT_EQ(r->modality, "CT");

  // Slices in position order: the k axis points along the slice normal, and
  // every slice lies one spacing further along it.
  const Vec3 normal = column(g.direction, 2);
  const Vec3 first = g.indexToLps({0, 0, 0}), last = g.indexToLps({0, 0, 133});
  EXPECT_NEAR(dot(last - first, normal), 133 * 3.0, 0.5);

  // Anatomy confirms the order: k grows towards the head (LPS +z), so the last
  // slices cut through the air-filled lungs and the first through the pelvis.
  EXPECT_GT(g.direction[2][2], 0.99);
  auto air_fraction = [&](int64_t k) {
    int64_t air = 0, all = 0;
    for (int64_t j = 180; j < 300; ++j)
      for (int64_t i = 130; i < 390; ++i, ++all) air += r->volume.at(i, j, k) < -500;
    return double(air) / all;
  };
  EXPECT_GT(air_fraction(125), 0.3) << "chest (lungs) at the top";
  EXPECT_LT(air_fraction(5), 0.15) << "pelvis at the bottom";

  // Air outside the body is about −1000 HU, and so is most of the corner voxels.
  EXPECT_LT(r->volume.at(2, 2, 67), -900);
  // The only non-image files (LICENSE.txt, CITATION.txt) are left out with a warning.
  ASSERT_EQ(r->warnings.size(), 1u);
  EXPECT_NE(r->warnings[0].find("left out 2"), std::string::npos) << r->warnings[0];
}

// The same series as an anonymiser hands it over: UIDs removed (or blank) and the
// files renamed without an extension, in a scratch copy.
void expectAnonymisedCopyReadsAsOneSeries(test::UidTreatment treatment) {
  OSTEON_REQUIRE_REAL_CT(folder);
  test::TempDir copy;
  int n = 0;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    if (entry.path().extension() != ".dcm") continue;
    const std::filesystem::path target = copy.path() / ("IMG" + std::to_string(n++));
    std::filesystem::copy_file(entry.path(), target);
    std::filesystem::permissions(target, std::filesystem::perms::owner_write, std::filesystem::perm_options::add);
    test::anonymiseDicomUids(target, treatment);
  }
  ASSERT_EQ(n, 134);
  auto r = readCtVolume(copy.path());
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r->volume.geometry.size, (Index3{512, 512, 134}));
  EXPECT_EQ(r->series.size(), 1u);
  EXPECT_TRUE(r->warnings.empty());
  EXPECT_EQ(r->series_grouping.rfind("geometry", 0), 0) << r->series_grouping;
  auto original = readCtVolume(folder);
  ASSERT_TRUE(original) << original.error().message;
  EXPECT_EQ(r->volume.voxels, original->volume.voxels);
  EXPECT_TRUE(r->volume.geometry.sameGrid(original->volume.geometry));
}

TEST(RealCt, WithItsUidsRemovedAndNoFileExtensionsItIsStillOneSeries) {
  expectAnonymisedCopyReadsAsOneSeries(test::UidTreatment::Removed);
}

TEST(RealCt, WithBlankUidsItIsStillOneSeries) { expectAnonymisedCopyReadsAsOneSeries(test::UidTreatment::Blank); }

}  // namespace
}  // namespace osteon::io
