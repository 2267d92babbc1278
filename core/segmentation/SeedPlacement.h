#pragma once
// Where a user's seed starts growth. A seed may be clicked anywhere in a bone, as
// in 3D Slicer's "grow from seeds": on the cortex, in trabecular bone, or in the
// marrow (fatty marrow is below 0 HU). Growth runs in the bone range, so a seed
// off it is moved: to the brightest bone voxel close by, or, when the seed lies
// inside a bone, onto the cortex that encloses it.

#include <optional>
#include <string>
#include <vector>

#include "common/Vec3.h"
#include "segmentation/SeedPropagation.h"

namespace osteon::segmentation {

// placeSeed asserts snap_mm, enclosure_mm, min_area_mm2 >= 0 and
// 0 <= rays_may_miss < rays; SegmentationParams' validate() keeps them so.
struct SeedPlacementOptions {
  double snap_mm = 2.0;        // a seed this near bone snaps to its brightest voxel
  double enclosure_mm = 40.0;  // how far rays look for the enclosing cortex
  int rays = 16;               // rays cast in the seed's slice
  int rays_may_miss = 3;       // rays that may escape through gaps in a broken cortex
  double min_area_mm2 = 6.0;   // bone is a region of at least this area in its slice, not a speck of noise
};

struct PlacedSeed {
  enum class How { OnBone, Snapped, InsideCortex };
  How how = How::OnBone;
  std::vector<int64_t> voxels;  // where growth starts (linear offsets), never empty
  double moved_mm = 0;          // from the seed to the nearest of them
  Vec3 moved_to_lps_mm{0, 0, 0};
};

// Why a seed was refused: what lies there and how far the nearest bone is.
struct SeedRefusal {
  int hu = 0;                             // smoothed HU at the seed
  std::optional<double> nearest_bone_mm;  // within options.enclosure_mm
  int rays_hit = 0;                       // of options.rays
};

// The seed at voxel `seed` (linear offset) placed as above, or why it cannot be.
// Bone is a region of the domain's range covering min_area_mm2 in its slice.
// Rays are cast in the seed's slice and, when too many escape there, in the slice
// on either side; each ray stops at the first bone voxel it meets.
std::optional<PlacedSeed> placeSeed(const GrowthDomain& domain, int64_t seed, const SeedPlacementOptions& options,
                                    SeedRefusal* refusal = nullptr);

}  // namespace osteon::segmentation
