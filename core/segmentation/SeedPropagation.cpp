#include "segmentation/SeedPropagation.h"

#include <algorithm>

namespace osteon::segmentation {

SliceInputs GrowthDomain::slice(int64_t k) const {
  const int64_t w = hu->geometry.size[0], h = hu->geometry.size[1];
  SliceInputs s;
  s.hu = hu->voxels.data() + k * w * h;
  s.allowed = allowed ? allowed->voxels.data() + k * w * h : nullptr;
  s.width = w;
  s.height = h;
  return s;
}

bool GrowthDomain::qualifies(int64_t voxel) const {
  return range.contains(hu->voxels[static_cast<size_t>(voxel)]) &&
         (allowed == nullptr || allowed->voxels[static_cast<size_t>(voxel)] != 0);
}

PropagationResult propagateSeeds(const GrowthDomain& domain, RegionVolume& claim, const std::vector<int64_t>& seeds,
                                 RegionId id) {
  const VolumeGeometry& g = domain.hu->geometry;
  const int64_t w = g.size[0], h = g.size[1], slice_pixels = w * h;
  const int64_t half = domain.window / 2;
  PropagationResult result;

  struct Pending {
    int64_t slice;
    std::vector<int32_t> pixels;
  };
  std::vector<Pending> work;
  auto grow = [&](int64_t k, int32_t pixel) {
    RegionId* claim_slice = claim.voxels.data() + k * slice_pixels;
    std::vector<int32_t> region = growRegionInSlice(domain.slice(k), claim_slice, pixel, domain.range, id);
    if (region.empty()) return;
    result.voxels += static_cast<int64_t>(region.size());
    ++result.regions;
    work.push_back({k, std::move(region)});
  };

  for (int64_t seed : seeds) {
    if (seed < 0 || seed >= g.voxelCount()) continue;
    const RegionId owner = claim.voxels[static_cast<size_t>(seed)];
    if (owner != 0 && owner != id) {
      if (std::find(result.seeds_met.begin(), result.seeds_met.end(), owner) == result.seeds_met.end())
        result.seeds_met.push_back(owner);
      continue;
    }
    grow(seed / slice_pixels, static_cast<int32_t>(seed % slice_pixels));
  }

  while (!work.empty()) {
    Pending region = std::move(work.back());
    work.pop_back();
    for (int64_t dk : {-1, 1}) {
      const int64_t k = region.slice + dk;
      if (k < 0 || k >= g.size[2]) continue;
      const int64_t base = k * slice_pixels;
      for (int32_t p : region.pixels) {
        const int64_t x = p % w, y = p / w;
        for (int64_t ny = std::max<int64_t>(0, y - half); ny <= std::min(h - 1, y + half); ++ny)
          for (int64_t nx = std::max<int64_t>(0, x - half); nx <= std::min(w - 1, x + half); ++nx) {
            const int64_t q = ny * w + nx;
            if (claim.voxels[static_cast<size_t>(base + q)] != 0 || !domain.qualifies(base + q)) continue;
            grow(k, static_cast<int32_t>(q));
          }
      }
    }
  }
  return result;
}

}  // namespace osteon::segmentation
