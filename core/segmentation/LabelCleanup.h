#pragma once
// Final check of every bone: one 6-connected piece (or one per piece its seeds
// lie in), with no enclosed cavity.

#include <cstdint>
#include <vector>

#include "segmentation/RegionGrowing.h"

namespace osteon::segmentation {

struct CleanupReport {
  int64_t fragment_voxels_removed = 0;  // pieces neither a bone's largest nor seeded
  int64_t cavity_voxels_filled = 0;     // background enclosed by one bone
};

// For every id: keeps its largest 6-connected component and every component
// holding one of its seeds (`seeds[id]`, voxel offsets; a user who seeds a second
// piece of a bone means it), other pieces become background; then fills
// background voxels that the id encloses, i.e. that cannot be reached from
// outside the id's bounding box through 6-connected voxels of other values.
CleanupReport keepLargestPieceAndFillCavities(RegionVolume& regions,
                                              const std::vector<std::vector<int64_t>>& seeds = {});

}  // namespace osteon::segmentation
