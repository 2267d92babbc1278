#pragma once
// Small hand-made CT volumes for the segmentation tests.

#include <cmath>
#include <functional>

#include "common/Volume.h"

namespace osteon::test {

// A CT of `size` voxels, 1 mm apart, origin at 0, every voxel set by hu(i, j, k).
inline CtVolume makeCt(const Index3& size, const std::function<int(int64_t, int64_t, int64_t)>& hu) {
  VolumeGeometry g;
  g.size = size;
  CtVolume ct(g);
  for (int64_t k = 0; k < size[2]; ++k)
    for (int64_t j = 0; j < size[1]; ++j)
      for (int64_t i = 0; i < size[0]; ++i) ct.at(i, j, k) = static_cast<int16_t>(hu(i, j, k));
  return ct;
}

inline double distance2d(double x, double y, double cx, double cy) { return std::hypot(x - cx, y - cy); }

}  // namespace osteon::test
