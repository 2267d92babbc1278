#pragma once
// Final check of every bone: one 6-connected piece, with no enclosed cavity.

#include <cstdint>
#include <vector>

#include "segmentation/RegionGrowing.h"

namespace osteon::segmentation {

struct CleanupReport {
  int64_t fragment_voxels_removed = 0;  // pieces not 6-connected to a bone's largest piece
  int64_t cavity_voxels_filled = 0;     // background enclosed by one bone
};

// For every id: keeps its largest 6-connected component (other pieces become
// background) and fills background voxels that the id encloses, i.e. that cannot
// be reached from outside the id's bounding box through 6-connected voxels of
// other values.
CleanupReport keepLargestPieceAndFillCavities(RegionVolume& regions);

}  // namespace osteon::segmentation
