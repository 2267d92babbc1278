#pragma once
// Grey-level dilation and erosion with box-shaped windows, separable, O(1) per
// voxel whatever the window (a monotonic deque per line, van Herk / Gil–Werman).

#include <cstdint>
#include <vector>

#include "common/Volume.h"

namespace osteon::segmentation {

// values: a size[0] × size[1] × size[2] box, x fastest. Replaces each value by the
// max (take_max) or min over ±reach along `axis`, the window clipped at the box's ends.
void slidingExtremum(std::vector<int>& values, const Index3& size, int axis, int64_t reach, bool take_max);

// Closing (max then min) over ±reach[axis] along every axis with reach > 0.
void greyClosing(std::vector<int>& values, const Index3& size, const Index3& reach);

// A CT's values in a box of its voxels, as the filters above take them.
struct ValuesInBox {
  IndexBox box;
  Index3 size{0, 0, 0};  // box.extent()
  std::vector<int> values;

  // `voxel` in volume indices, inside the box.
  size_t offsetOf(const Index3& voxel) const {
    return static_cast<size_t>(((voxel[2] - box.lo[2]) * size[1] + (voxel[1] - box.lo[1])) * size[0] +
                               (voxel[0] - box.lo[0]));
  }
  int at(const Index3& voxel) const { return values[offsetOf(voxel)]; }
};

// The values of `ct` in `box` (clipped to the volume).
ValuesInBox valuesInBox(const CtVolume& ct, const IndexBox& box);

}  // namespace osteon::segmentation
