// The perturbation suite's changes to a labelled case (evaluation/Perturbations.h):
// each keeps the CT, its reference and its seeds consistent with one another.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "SyntheticCt.h"
#include "evaluation/Perturbations.h"

namespace osteon::evaluation {
namespace {

// A ball of radius 10 mm (value 1, bone) in soft tissue, on a 1 mm grid, with
// one seed at its centre.
ReferenceCase ballCase() {
  ReferenceCase c;
  c.name = "ball";
  c.ct = test::makeCt({40, 40, 40}, [](int64_t i, int64_t j, int64_t k) {
    return std::hypot(i - 20.0, j - 20.0, k - 20.0) <= 10 ? 800 : 40;
  });
  c.labels = Volume<int16_t>(c.ct.geometry, 0);
  for (size_t v = 0; v < c.ct.voxels.size(); ++v) c.labels.voxels[v] = c.ct.voxels[v] == 800;
  c.value["ball"] = 1;
  c.is_bone[1] = true;
  BoneSeeds seed;
  seed.name = "ball";
  seed.points_lps_mm = {c.ct.geometry.indexToLps({20, 20, 20})};
  c.interior_seeds = {seed};
  return c;
}

double labelledMm3(const ReferenceCase& c) {
  return static_cast<double>(std::count(c.labels.voxels.begin(), c.labels.voxels.end(), int16_t{1})) *
         c.labels.geometry.voxelVolumeMm3();
}

TEST(Perturbations, TheScansOwnNoiseIsEstimatedFromItsSoftTissue) {
  CtVolume ct = test::makeCt({64, 64, 8}, [](int64_t, int64_t, int64_t) { return 40; });
  changeIntensities(ct, 1, 0, 20.0, 7);
  EXPECT_NEAR(noiseSigmaHu(ct), 20.0, 2.0);
}

TEST(Perturbations, ResamplingKeepsTheBonesVolumeAndTheSeedsPosition) {
  const ReferenceCase c = ballCase();
  for (double mm : {0.7, 1.5, 3.0}) {
    const ReferenceCase r = resampledAroundBones(c, mm, 5.0);
    EXPECT_DOUBLE_EQ(r.ct.geometry.spacing_mm[0], mm);
    EXPECT_NEAR(labelledMm3(r), labelledMm3(c), 0.12 * labelledMm3(c)) << mm << " mm";
    EXPECT_EQ(r.interior_seeds.front().points_lps_mm, c.interior_seeds.front().points_lps_mm);
    const Vec3 at = r.ct.geometry.lpsToIndex(c.interior_seeds.front().points_lps_mm.front());
    EXPECT_EQ(r.ct.at(std::lround(at[0]), std::lround(at[1]), std::lround(at[2])), 800) << "bone at the seed";
  }
}

TEST(Perturbations, AHalfKeepsOnlyTheSeedsInsideIt) {
  const ReferenceCase c = ballCase();
  const ReferenceCase lower = croppedToHalf(c, 2, false), upper = croppedToHalf(c, 2, true);
  EXPECT_EQ(lower.ct.geometry.size[2], 20);
  EXPECT_EQ(upper.ct.geometry.size[2], 20);
  EXPECT_TRUE(lower.interior_seeds.empty()) << "the seed at slice 20 lies in the upper half";
  ASSERT_EQ(upper.interior_seeds.size(), 1u);
  EXPECT_EQ(upper.labels.at(20, 20, 0), c.labels.at(20, 20, 20));
}

TEST(Perturbations, AMovedSeedLiesAtLeastTwoMillimetresInsideItsBoneAndAway) {
  const ReferenceCase c = ballCase();
  const Vec3 centre = c.interior_seeds.front().points_lps_mm.front();
  for (unsigned draw : {1u, 2u, 3u}) {
    const Vec3 p = withSeedsMoved(c, 2.0, 2.0, draw).interior_seeds.front().points_lps_mm.front();
    EXPECT_GE(norm(p - centre), 2.0);
    EXPECT_LE(norm(p - centre), 8.0 + 1e-9) << "at least 2 mm inside a 10 mm ball";
  }
}

}  // namespace
}  // namespace osteon::evaluation
