#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "phantom/GaussianBlur.h"

namespace osteon::phantom {
namespace {

VolumeGeometry cube(int64_t n, double spacing) {
  VolumeGeometry g;
  g.size = {n, n, n};
  g.spacing_mm = {spacing, spacing, spacing};
  return g;
}

TEST(GaussianBlur, ConservesTheTotalAwayFromTheEdges) {
  const VolumeGeometry g = cube(21, 0.5);
  std::vector<float> v(static_cast<size_t>(g.voxelCount()), 0.0f);
  v[static_cast<size_t>(g.offset(10, 10, 10))] = 1000.0f;
  gaussianBlur(v, g, 1.0);
  EXPECT_NEAR(std::accumulate(v.begin(), v.end(), 0.0), 1000.0, 0.01);
}

TEST(GaussianBlur, ImpulseSpreadsWithTheGivenSigma) {
  // Variance along x of a blurred impulse equals sigma² (in voxels: (1 mm / 0.5 mm)²).
  const VolumeGeometry g = cube(31, 0.5);
  std::vector<float> v(static_cast<size_t>(g.voxelCount()), 0.0f);
  v[static_cast<size_t>(g.offset(15, 15, 15))] = 1.0f;
  gaussianBlur(v, g, 1.0);
  double variance = 0;
  for (int64_t i = 0; i < 31; ++i) {
    double line = 0;
    for (int64_t j = 0; j < 31; ++j)
      for (int64_t k = 0; k < 31; ++k) line += v[static_cast<size_t>(g.offset(i, j, k))];
    variance += line * (i - 15) * (i - 15);
  }
  EXPECT_NEAR(variance, 4.0, 0.05);
}

TEST(GaussianBlur, UniformVolumeStaysUniformAndZeroSigmaChangesNothing) {
  const VolumeGeometry g = cube(9, 1.0);
  std::vector<float> v(static_cast<size_t>(g.voxelCount()), 42.0f);
  gaussianBlur(v, g, 1.5);
  for (float x : v) EXPECT_NEAR(x, 42.0f, 1e-3);
  std::vector<float> w(static_cast<size_t>(g.voxelCount()));
  std::iota(w.begin(), w.end(), 0.0f);
  const std::vector<float> before = w;
  gaussianBlur(w, g, 0.0);
  EXPECT_EQ(w, before);
}

}  // namespace
}  // namespace osteon::phantom
