#pragma once
// Beyond the paper: bones that touch. When the seeds of several bones reach one
// connected region, the region is split between them by competitive growth.

#include <vector>

#include "segmentation/SeedPropagation.h"

namespace osteon::segmentation {

struct BoneMarkers {
  RegionId id = 0;
  std::vector<int64_t> seeds;  // linear voxel offsets
};

// Re-distributes every voxel of `claim` whose id is one of the bones' ids among
// those bones: all bones grow at once from their seeds through the growth
// connectivity, always taking next the brightest voxel any front touches (a
// marker watershed on the inverted CT). A voxel thus goes to the bone that
// reaches it through the brightest path, and the bones meet along the darkest
// line between them: the joint space, or the partial-volume bridge across it.
// Seeds start at the top of the range, whatever their own HU: the brightest seed
// does not win just by being brightest.
// Voxels no front reaches are released (id 0). Returns the number of voxels
// whose id changed.
int64_t splitTouchingBones(const GrowthDomain& domain, RegionVolume& claim, const std::vector<BoneMarkers>& bones);

}  // namespace osteon::segmentation
