#pragma once
// Measurements on label volumes for tests: components, gaps, overlap.

#include <cstdint>
#include <vector>

#include "common/Volume.h"

namespace osteon::test {

// Number of 6-connected components of the voxels where mask(value) is true.
template <class T, class Mask>
int64_t countComponents(const Volume<T>& volume, Mask mask);

// Smallest distance in mm between the centre of a voxel of label a and the centre
// of a voxel of label b (brute force over a grid of boundary voxels). The tissue
// gap between the two bones is about this minus one voxel.
double minimumGapMm(const LabelImage& labels, uint8_t a, uint8_t b);

// Labels each 6-connected component where mask is true; returns per-voxel ids
// (0 = not in mask) and the number of components.
std::vector<int32_t> labelComponents(const VolumeGeometry& g, const std::vector<bool>& mask, int32_t& count);

template <class T, class Mask>
int64_t countComponents(const Volume<T>& volume, Mask mask) {
  std::vector<bool> m(volume.voxels.size());
  for (size_t i = 0; i < m.size(); ++i) m[i] = mask(volume.voxels[i]);
  int32_t count = 0;
  labelComponents(volume.geometry, m, count);
  return count;
}

}  // namespace osteon::test
