#pragma once
// Grey-level dilation and erosion with box-shaped windows, separable, O(1) per
// voxel whatever the window (a monotonic deque per line, van Herk / Gil–Werman).

#include <cstdint>
#include <vector>

#include "common/Vec3.h"

namespace osteon::segmentation {

// values: a size[0] × size[1] × size[2] box, x fastest. Replaces each value by the
// max (take_max) or min over ±reach along `axis`, the window clipped at the box's ends.
void slidingExtremum(std::vector<int>& values, const Index3& size, int axis, int64_t reach, bool take_max);

// Closing (max then min) over ±reach[axis] along every axis with reach > 0.
void greyClosing(std::vector<int>& values, const Index3& size, const Index3& reach);

}  // namespace osteon::segmentation
