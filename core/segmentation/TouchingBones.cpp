#include "segmentation/TouchingBones.h"

#include <algorithm>
#include <limits>

namespace osteon::segmentation {
namespace {

constexpr RegionId kUnassigned = std::numeric_limits<RegionId>::max();

// Buckets of voxel offsets by HU, visited from the brightest down. A voxel's
// priority is the dimmest HU on the path that reached it, so the level only
// ever decreases and one sweep down the buckets suffices.
class DescendingBucketQueue {
 public:
  explicit DescendingBucketQueue(HuRange range)
      : lower_(range.lower), buckets_(static_cast<size_t>(range.upper - range.lower + 1)) {}

  void push(int hu, int64_t voxel) {
    const size_t b = static_cast<size_t>(std::clamp(hu, lower_, lower_ + static_cast<int>(buckets_.size()) - 1) - lower_);
    buckets_[b].push_back(voxel);
    top_ = std::max(top_, static_cast<int64_t>(b));
  }
  // Next voxel in order of decreasing priority, first in first out within a level.
  bool pop(int64_t& voxel, int& level) {
    for (; top_ >= 0; --top_) {
      std::vector<int64_t>& bucket = buckets_[static_cast<size_t>(top_)];
      size_t& head = heads_[static_cast<size_t>(top_)];
      if (head < bucket.size()) {
        voxel = bucket[head++];
        level = lower_ + static_cast<int>(top_);
        return true;
      }
      std::vector<int64_t>().swap(bucket);
    }
    return false;
  }

 private:
  int lower_;
  std::vector<std::vector<int64_t>> buckets_;
  std::vector<size_t> heads_ = std::vector<size_t>(buckets_.size(), 0);
  int64_t top_ = -1;
};

}  // namespace

int64_t splitTouchingBones(const GrowthDomain& domain, RegionVolume& claim, const std::vector<BoneMarkers>& bones) {
  const CtVolume& hu = *domain.hu;
  std::vector<bool> in_group(size_t{kUnassigned} + 1, false);
  for (const BoneMarkers& b : bones) in_group[b.id] = true;

  std::vector<RegionId> before;
  std::vector<int64_t> members;
  for (size_t v = 0; v < claim.voxels.size(); ++v)
    if (claim.voxels[v] != 0 && in_group[claim.voxels[v]]) {
      members.push_back(static_cast<int64_t>(v));
      before.push_back(claim.voxels[v]);
      claim.voxels[v] = kUnassigned;
    }

  DescendingBucketQueue queue(domain.range);
  for (const BoneMarkers& b : bones)
    for (int64_t s : b.seeds) {
      if (s < 0 || s >= static_cast<int64_t>(claim.voxels.size()) || claim.voxels[static_cast<size_t>(s)] != kUnassigned)
        continue;
      // A seed enters at the top: its own HU does not cap its paths, so a seed on
      // the dim inner edge of a cortex competes as well as one on its brightest part.
      claim.voxels[static_cast<size_t>(s)] = b.id;
      queue.push(domain.range.upper, s);
    }

  int64_t voxel = 0;
  int level = 0;
  while (queue.pop(voxel, level)) {
    const RegionId id = claim.voxels[static_cast<size_t>(voxel)];
    forEachGrowthNeighbour(hu.geometry, domain.window, voxel, [&](int64_t n) {
      RegionId& c = claim.voxels[static_cast<size_t>(n)];
      if (c != kUnassigned) return;
      c = id;
      queue.push(std::min<int>(level, hu.voxels[static_cast<size_t>(n)]), n);
    });
  }

  int64_t changed = 0;
  for (size_t m = 0; m < members.size(); ++m) {
    RegionId& c = claim.voxels[static_cast<size_t>(members[m])];
    if (c == kUnassigned) c = 0;
    changed += c != before[m];
  }
  return changed;
}

}  // namespace osteon::segmentation
