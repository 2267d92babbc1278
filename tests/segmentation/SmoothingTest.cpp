#include "segmentation/Smoothing.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "SyntheticCt.h"

namespace osteon::segmentation {
namespace {

// A step edge (0 HU | 1000 HU at i = 16) with Gaussian noise of sigma 40 HU, on
// a grid of `spacing_mm` along every axis.
CtVolume noisyEdge(double spacing_mm = 1.0) {
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0, 40);
  CtVolume ct = test::makeCt({32, 32, 6}, [&](int64_t i, int64_t, int64_t) {
    return static_cast<int>(std::lround((i < 16 ? 0 : 1000) + noise(rng)));
  });
  ct.geometry.spacing_mm = {spacing_mm, spacing_mm, spacing_mm};
  return ct;
}

// Standard deviation of the voxels with i in [i0, i1], which should all be equal.
double spread(const CtVolume& ct, int64_t i0, int64_t i1) {
  double sum = 0, sum2 = 0, n = 0;
  for (int64_t k = 0; k < 6; ++k)
    for (int64_t j = 0; j < 32; ++j)
      for (int64_t i = i0; i <= i1; ++i) {
        const double v = ct.at(i, j, k);
        sum += v, sum2 += v * v, ++n;
      }
  return std::sqrt(sum2 / n - (sum / n) * (sum / n));
}

struct Case {
  SmoothingMode mode;
  SmoothingFilter filter;
  double time_step;
  double spacing_mm = 1.0;  // the knee's 0.35 mm pixels once tripled the noise: ITK's time step is in mm²
};

class SmoothingModes : public testing::TestWithParam<Case> {};

TEST_P(SmoothingModes, ReducesNoiseAndKeepsTheEdge) {
  const CtVolume ct = noisyEdge(GetParam().spacing_mm);
  SmoothingParams p;
  p.mode = GetParam().mode;
  p.filter = GetParam().filter;
  p.time_step = GetParam().time_step;
  p.iterations = 5;
  auto smoothed = smoothCt(ct, p);
  ASSERT_TRUE(smoothed.ok()) << smoothed.error().message;
  ASSERT_TRUE(smoothed->geometry.sameGrid(ct.geometry));
  EXPECT_LT(spread(*smoothed, 2, 12), 0.8 * spread(ct, 2, 12));
  EXPECT_LT(spread(*smoothed, 19, 29), 0.8 * spread(ct, 19, 29));
  // Edge-preserving: the two sides stay about 1000 HU apart right at the edge.
  double left = 0, right = 0;
  for (int64_t j = 0; j < 32; ++j) left += smoothed->at(14, j, 3), right += smoothed->at(17, j, 3);
  EXPECT_GT((right - left) / 32, 850);
}

INSTANTIATE_TEST_SUITE_P(Smoothing, SmoothingModes,
                         testing::Values(Case{SmoothingMode::PerSlice, SmoothingFilter::CurvatureFlow, 0.2},
                                         Case{SmoothingMode::Volume, SmoothingFilter::CurvatureFlow, 0.1},
                                         Case{SmoothingMode::PerSlice, SmoothingFilter::MinMaxCurvatureFlow, 0.2},
                                         Case{SmoothingMode::PerSlice, SmoothingFilter::CurvatureFlow, 0.2, 0.35},
                                         Case{SmoothingMode::Volume, SmoothingFilter::CurvatureFlow, 0.1, 0.35},
                                         Case{SmoothingMode::PerSlice, SmoothingFilter::MinMaxCurvatureFlow, 0.2,
                                              0.35}),
                         [](const testing::TestParamInfo<Case>& param) {
                           const long micrometres = std::lround(param.param.spacing_mm * 1000);
                           return std::string(toString(param.param.mode)) + "_" + toString(param.param.filter) + "_" +
                                  std::to_string(micrometres) + "um";
                         });

TEST(Smoothing, NoneReturnsTheSameVoxels) {
  const CtVolume ct = noisyEdge();
  SmoothingParams p;
  p.mode = SmoothingMode::None;
  auto out = smoothCt(ct, p);
  ASSERT_TRUE(out.ok());
  EXPECT_EQ(out->voxels, ct.voxels);
}

TEST(Smoothing, TimeStepBeyondStabilityIsRefusedByName) {
  SegmentationParams p;
  p.smoothing.mode = SmoothingMode::Volume;
  p.smoothing.time_step = 0.2;
  const Status s = validate(p);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message.find("segmentation.smoothing.time_step"), std::string::npos);
}

}  // namespace
}  // namespace osteon::segmentation
