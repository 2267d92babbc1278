#pragma once
// Stage 4: seed propagation. A bone's regions are grown slice by slice: every
// pixel of a region in slice k looks at an n×n window in slices k−1 and k+1, and
// the in-range pixels it finds there seed new regions of the same bone.

#include <cstdint>
#include <vector>

#include "segmentation/RegionGrowing.h"

namespace osteon::segmentation {

// Where regions may grow: voxels of `hu` within `range` and, when `allowed` is
// given, where it is non-zero. Both volumes outlive the domain.
struct GrowthDomain {
  const CtVolume* hu = nullptr;              // smoothed CT
  const Volume<uint8_t>* allowed = nullptr;  // e.g. the body mask; nullptr = everywhere
  HuRange range;
  int window = 3;  // propagation window n (odd)

  SliceInputs slice(int64_t k) const;
  bool qualifies(int64_t voxel) const;  // in range and allowed
};

struct PropagationResult {
  int64_t voxels = 0;               // voxels newly claimed by this call
  int64_t regions = 0;              // slice regions grown
  std::vector<RegionId> seeds_met;  // ids that had already claimed one of the seeds
};

// Grows `id` from the seed voxels (linear offsets) through all slices it reaches,
// claiming unclaimed qualifying voxels in `claim`. A seed that another id has
// already claimed is not grown; that id is listed in seeds_met, so the caller
// knows that both bones reach one connected region.
PropagationResult propagateSeeds(const GrowthDomain& domain, RegionVolume& claim, const std::vector<int64_t>& seeds,
                                 RegionId id);

// Calls visit(neighbour offset) for every neighbour of `voxel` in the growth
// connectivity: the 8 in-slice neighbours and the n×n windows in slices k±1.
template <class Visit>
void forEachGrowthNeighbour(const VolumeGeometry& g, int window, int64_t voxel, Visit&& visit);

template <class Visit>
void forEachGrowthNeighbour(const VolumeGeometry& g, int window, int64_t voxel, Visit&& visit) {
  const int64_t w = g.size[0], h = g.size[1], d = g.size[2];
  const int64_t x = voxel % w, y = (voxel / w) % h, z = voxel / (w * h);
  const int64_t half = window / 2;
  for (int64_t dz = -1; dz <= 1; ++dz) {
    const int64_t nz = z + dz;
    if (nz < 0 || nz >= d) continue;
    const int64_t r = dz == 0 ? 1 : half;
    for (int64_t ny = std::max<int64_t>(0, y - r); ny <= std::min(h - 1, y + r); ++ny)
      for (int64_t nx = std::max<int64_t>(0, x - r); nx <= std::min(w - 1, x + r); ++nx) {
        if (dz == 0 && nx == x && ny == y) continue;
        visit((nz * h + ny) * w + nx);
      }
  }
}

}  // namespace osteon::segmentation
