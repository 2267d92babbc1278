#include "segmentation/DimBoneEdges.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "segmentation/GreyMorphology.h"

namespace osteon::segmentation {
namespace {

// Dim bone lies beside the bright: how far beyond the box of all regions it is
// looked for, mm (a vertebral body reaches about this far in front of the part of
// its rim a fixed threshold keeps).
constexpr double kSearchMarginMm = 20.0;

}  // namespace

int64_t growDimBoneEdges(const GrowthDomain& domain, RegionVolume& claim, const DimEdgeOptions& options) {
  const CtVolume& hu = *domain.hu;
  const VolumeGeometry& g = hu.geometry;
  IndexBox claimed;
  for (size_t v = 0; v < claim.voxels.size(); ++v)
    if (claim.voxels[v] != 0) claimed.include(g.indexOf(static_cast<int64_t>(v)));
  if (claimed.empty()) return 0;
  Index3 reach, margin;
  for (int a = 0; a < 3; ++a) {
    reach[a] = std::max<int64_t>(1, std::lround(options.reach_mm / g.spacing_mm[a]));
    margin[a] = reach[a] + std::lround(kSearchMarginMm / g.spacing_mm[a]);
  }
  // The brightest voxel within reach, in the box searched.
  ValuesInBox local_max = valuesInBox(hu, claimed.grownBy(margin));
  for (int a = 0; a < 3; ++a) slidingExtremum(local_max.values, local_max.size, a, reach[a], true);
  const IndexBox& box = local_max.box;

  auto joins = [&](int64_t v, const Index3& i) {
    if (!box.contains(i)) return false;
    const size_t n = static_cast<size_t>(v);
    if (claim.voxels[n] != 0 || (domain.allowed && domain.allowed->voxels[n] == 0)) return false;
    const double value = hu.voxels[n];
    if (value > domain.range.upper || value < options.floor_hu) return false;
    return value >= domain.range.lower || 2.0 * value >= options.soft_tissue_hu + local_max.at(i);
  };
  // In-slice first, then across slices: within a slice a bone's dim parts meet
  // its own bright ones (a vertebral body its pedicles); across slices the
  // neighbour across the disc could arrive first through the endplates' partial volume.
  const int64_t w = g.size[0], h = g.size[1], slice = w * h;
  int64_t added = 0;
  for (const bool across_slices : {false, true}) {
    std::vector<int64_t> front;
    for (int64_t z = box.lo[2]; z <= box.hi[2]; ++z)
      for (int64_t y = box.lo[1]; y <= box.hi[1]; ++y)
        for (int64_t x = box.lo[0]; x <= box.hi[0]; ++x) {
          const int64_t v = g.offset(x, y, z);
          if (claim.voxels[static_cast<size_t>(v)] != 0) front.push_back(v);
        }
    for (size_t n = 0; n < front.size(); ++n) {
      const int64_t v = front[n];
      const Index3 i = g.indexOf(v);
      const int64_t steps = across_slices ? 6 : 4;
      const Index3 next[6] = {{i[0] - 1, i[1], i[2]}, {i[0] + 1, i[1], i[2]}, {i[0], i[1] - 1, i[2]},
                              {i[0], i[1] + 1, i[2]}, {i[0], i[1], i[2] - 1}, {i[0], i[1], i[2] + 1}};
      for (int64_t s = 0; s < steps; ++s) {
        const Index3& q = next[s];
        const int64_t offset = v + (q[0] - i[0]) + (q[1] - i[1]) * w + (q[2] - i[2]) * slice;
        if (!joins(offset, q)) continue;
        claim.voxels[static_cast<size_t>(offset)] = claim.voxels[static_cast<size_t>(v)];
        front.push_back(offset);
        ++added;
      }
    }
  }
  return added;
}

}  // namespace osteon::segmentation
