#include "segmentation/ThinContacts.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "common/DistanceTransform.h"
#include "common/FaceNeighbours.h"
#include "segmentation/SliceOutside.h"

namespace osteon::segmentation {

std::vector<std::vector<int64_t>> coresBeyondThinContacts(const VolumeGeometry& g, const std::vector<int64_t>& group,
                                                          double depth_mm, double min_core_voxels) {
  if (group.empty()) return {};
  // Work in the group's box with a one-voxel margin, so that its outside is outside.
  const IndexBox around = boundingBox(g, group).grownBy({1, 1, 1});
  const Index3& lo = around.lo;
  VolumeGeometry local = g;
  local.size = around.extent();
  auto localOffset = [&](int64_t v) {
    const Index3 p = g.indexOf(v);
    return local.offset(p[0] - lo[0], p[1] - lo[1], p[2] - lo[2]);
  };
  Volume<uint8_t> mask(local, 0);
  for (int64_t v : group) mask.voxels[static_cast<size_t>(localOffset(v))] = 1;
  // Filled across all three axes: a cortex broken in an axial slice is usually
  // whole in the coronal and sagittal ones.
  Volume<uint8_t> filled = mask;
  for (int axis = 0; axis < 3; ++axis) fillHolesAcross(mask, axis, filled);
  mask = std::move(filled);
  const std::vector<float> depth = squaredDistanceToOutside(mask);
  const float min_depth2 = static_cast<float>(depth_mm * depth_mm);

  // 6-connected cores.
  std::vector<int32_t> core(depth.size(), 0);
  std::vector<int64_t> core_size{0};
  std::vector<int64_t> stack;
  for (int64_t start = 0; start < static_cast<int64_t>(depth.size()); ++start) {
    if (core[static_cast<size_t>(start)] != 0 || depth[static_cast<size_t>(start)] < min_depth2) continue;
    const int32_t id = static_cast<int32_t>(core_size.size());
    core_size.push_back(0);
    core[static_cast<size_t>(start)] = id;
    stack.assign(1, start);
    while (!stack.empty()) {
      const int64_t v = stack.back();
      stack.pop_back();
      ++core_size[static_cast<size_t>(id)];
      forEachFaceNeighbour(local, v, [&](int64_t q, int) {
        if (core[static_cast<size_t>(q)] != 0 || depth[static_cast<size_t>(q)] < min_depth2) return;
        core[static_cast<size_t>(q)] = id;
        stack.push_back(q);
      });
    }
  }
  // Small cores are no bones.
  for (int32_t& id : core)
    if (id != 0 && static_cast<double>(core_size[static_cast<size_t>(id)]) < min_core_voxels) id = 0;
  // The cores reach out through the filled shape, all at once and one voxel per
  // step, as far as the surface (depth_mm); the group's voxels each reaches mark
  // its bone. The cortex around a marrow cavity is reached, the far side of a
  // thin contact is not.
  const double spacing = std::min({g.spacing_mm[0], g.spacing_mm[1], g.spacing_mm[2]});
  const int steps = static_cast<int>(std::ceil(depth_mm / spacing)) + 1;
  std::vector<int64_t> front, next_front;
  for (int64_t v = 0; v < static_cast<int64_t>(core.size()); ++v)
    if (core[static_cast<size_t>(v)] != 0) front.push_back(v);
  for (int step = 0; step < steps && !front.empty(); ++step) {
    next_front.clear();
    for (int64_t v : front) {
      forEachFaceNeighbour(local, v, [&](int64_t q, int) {
        if (core[static_cast<size_t>(q)] != 0 || !mask.voxels[static_cast<size_t>(q)]) return;
        core[static_cast<size_t>(q)] = core[static_cast<size_t>(v)];
        next_front.push_back(q);
      });
    }
    front.swap(next_front);
  }
  std::vector<std::vector<int64_t>> markers(core_size.size());
  for (int64_t v : group)
    if (const int32_t id = core[static_cast<size_t>(localOffset(v))]; id != 0)
      markers[static_cast<size_t>(id)].push_back(v);
  std::vector<std::vector<int64_t>> cores;
  for (std::vector<int64_t>& m : markers)
    if (!m.empty()) cores.push_back(std::move(m));
  if (cores.size() < 2) return {};
  return cores;
}

}  // namespace osteon::segmentation
