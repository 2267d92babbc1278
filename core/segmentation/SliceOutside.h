#pragma once
// What lies outside a shape in a slice: every pixel the slice's border reaches
// through open pixels, 4-connected. What it cannot reach is inside (holes filled).

#include <cstdint>
#include <vector>

#include "common/Parallel.h"
#include "common/Volume.h"

namespace osteon::segmentation {

// Sets outside[p] = 1 for every pixel of a width × height slice reached from its
// border through pixels where blocked(p) is false; `outside` is resized and zeroed.
template <class Blocked>
void markOutside(int64_t width, int64_t height, Blocked&& blocked, std::vector<uint8_t>& outside) {
  outside.assign(static_cast<size_t>(width * height), 0);
  std::vector<int64_t> queue;
  auto visit = [&](int64_t p) {
    if (outside[static_cast<size_t>(p)] || blocked(p)) return;
    outside[static_cast<size_t>(p)] = 1;
    queue.push_back(p);
  };
  for (int64_t x = 0; x < width; ++x) visit(x), visit((height - 1) * width + x);
  for (int64_t y = 0; y < height; ++y) visit(y * width), visit(y * width + width - 1);
  for (size_t next = 0; next < queue.size(); ++next) {
    const int64_t p = queue[next], x = p % width, y = p / width;
    if (x > 0) visit(p - 1);
    if (x + 1 < width) visit(p + 1);
    if (y > 0) visit(p - width);
    if (y + 1 < height) visit(p + width);
  }
}

// Every hole of every slice of `mask` across `axis` (what the slice's border
// cannot reach, 4-connected), set to 1 in `filled`; the slices on every core.
inline void fillHolesAcross(const Volume<uint8_t>& mask, int axis, Volume<uint8_t>& filled) {
  const VolumeGeometry& g = mask.geometry;
  const int u_axis = axis == 0 ? 1 : 0, v_axis = axis == 2 ? 1 : 2;
  const int64_t w = g.size[u_axis], h = g.size[v_axis];
  parallelFor(0, g.size[axis], [&](int64_t s) {
    std::vector<uint8_t> outside;
    auto voxel = [&](int64_t p) {
      Index3 i;
      i[axis] = s, i[u_axis] = p % w, i[v_axis] = p / w;
      return static_cast<size_t>(g.offset(i[0], i[1], i[2]));
    };
    markOutside(
        w, h, [&](int64_t p) { return mask.voxels[voxel(p)] != 0; }, outside);
    for (int64_t p = 0; p < w * h; ++p)
      if (!outside[static_cast<size_t>(p)]) filled.voxels[voxel(p)] = 1;
  });
}

}  // namespace osteon::segmentation
