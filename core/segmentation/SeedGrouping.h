#pragma once
// --auto: automatic seeds grouped into bones by the 3D connectivity of their
// regions, with groups of touching bones taken apart.

#include <cstdint>
#include <vector>

#include "segmentation/SeedSearch.h"

namespace osteon::segmentation {

struct SeedGroup {
  std::vector<int64_t> markers;  // voxel offsets the bone grows from
};

struct SeedGrouping {
  std::vector<SeedGroup> bones;
  int64_t dropped = 0;  // groups below params.auto_min_bone_volume_ml
  int64_t split = 0;    // groups that fell apart into several bones
};

// `kept_regions` marks the pixels of the seeds' regions (findAllSeeds). Seeds
// whose regions connect through the propagation window form a group; a group
// smaller than params.auto_min_bone_volume_ml is dropped. A group is split when
// raising the cortical threshold (params.auto_split_*) breaks it into two or more
// pieces of that volume, or, failing that, when its filled shape has two or more
// such cores deeper than params.touching_core_depth_mm (ThinContacts.h): each piece
// is a bone, marked by its own voxels; the voxels between them are shared out
// later by competitive growth.
SeedGrouping groupSeedsIntoBones(const CtVolume& smoothed, const std::vector<CandidateSeed>& seeds,
                                 const Volume<uint8_t>& kept_regions, const SegmentationParams& params);

}  // namespace osteon::segmentation
