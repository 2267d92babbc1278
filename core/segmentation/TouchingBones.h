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

// The segmenter fills these from validated SegmentationParams; the split asserts
// valley_radius_mm > 0 and barrier_factor >= 0.
struct SplitOptions {
  double valley_radius_mm = 1.5;  // dark valleys up to twice this wide slow the fronts
  double barrier_factor = 20;     // how much: see splitTouchingBones
  // Cores beyond thin contacts (ThinContacts.h) deeper than this, of at least
  // min_core_voxels, that hold the seeds of one bone only start that bone's
  // front from the whole core at once, mm; 0 = from the seeds alone.
  double core_depth_mm = 0;
  double min_core_voxels = 0;
  // Fronts slow where the bone is thin: a step costs (median depth / depth
  // here)^this more, so bones meet at the thinnest bone between their seeds; 0 = off.
  double thickness_weight = 0;
};

// Re-distributes every voxel of `claim` whose id is one of the bones' ids among
// those bones: all bones grow at once from their seeds through the growth
// connectivity, and each voxel goes to the bone whose front arrives first
// (Dijkstra). A step costs its length in mm, times 1 + barrier_factor × the depth
// of the dark valley it steps into (black top-hat of the CT over ±valley_radius_mm:
// the joint space, a disc, the partial-volume bridge across a gap) over the
// group's median HU above the bone threshold. So bones meet at the dark lines
// between them, and where there is none, halfway between their seeds, whatever
// the brightness of each seed: a seed in a dim vertebral body holds its own arch
// against a neighbour's seed on bright posterior elements. Voxels no front
// reaches are released (id 0). Returns the number of voxels whose id changed.
int64_t splitTouchingBones(const GrowthDomain& domain, RegionVolume& claim, const std::vector<BoneMarkers>& bones,
                           const SplitOptions& options = {});

}  // namespace osteon::segmentation
