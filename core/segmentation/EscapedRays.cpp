#include "segmentation/EscapedRays.h"

#include <limits>
#include <map>

namespace osteon::segmentation {

std::vector<int64_t> dropEscapedRayHits(const GrowthDomain& domain, std::vector<std::vector<PlacedSeed>>& placements) {
  std::vector<int64_t> dropped(placements.size(), 0);
  bool any_inside = false;
  for (const std::vector<PlacedSeed>& bone : placements)
    for (const PlacedSeed& p : bone) any_inside = any_inside || p.how == PlacedSeed::How::InsideCortex;
  if (!any_inside || placements.size() < 2) return dropped;

  // The region each seed voxel lies in, and how many seed voxels of each bone it holds.
  RegionVolume regions(domain.hu->geometry);
  RegionId next = 1;
  std::map<RegionId, std::vector<int64_t>> seeds_per_bone;  // region → count by bone
  for (size_t b = 0; b < placements.size(); ++b)
    for (const PlacedSeed& p : placements[b])
      for (int64_t v : p.voxels) {
        RegionId& r = regions.voxels[static_cast<size_t>(v)];
        if (r == 0) {
          if (next == std::numeric_limits<RegionId>::max()) return dropped;  // never in practice
          propagateSeeds(domain, regions, {v}, next++);
        }
        std::vector<int64_t>& counts = seeds_per_bone[r];
        counts.resize(placements.size(), 0);
        ++counts[b];
      }
  auto othersHoldAsMany = [&](RegionId r, size_t b) {
    const std::vector<int64_t>& counts = seeds_per_bone[r];
    for (size_t o = 0; o < counts.size(); ++o)
      if (o != b && counts[o] >= counts[b]) return true;
    return false;
  };
  for (size_t b = 0; b < placements.size(); ++b)
    for (PlacedSeed& p : placements[b]) {
      if (p.how != PlacedSeed::How::InsideCortex) continue;
      std::vector<int64_t> kept;
      for (int64_t v : p.voxels)
        if (!othersHoldAsMany(regions.voxels[static_cast<size_t>(v)], b)) kept.push_back(v);
      if (kept.empty() || kept.size() == p.voxels.size()) continue;
      dropped[b] += static_cast<int64_t>(p.voxels.size() - kept.size());
      p.voxels = std::move(kept);
    }
  return dropped;
}

}  // namespace osteon::segmentation
