#include "segmentation/TouchingBones.h"

#include "segmentation/GreyMorphology.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

namespace osteon::segmentation {
namespace {

constexpr RegionId kUnassigned = std::numeric_limits<RegionId>::max();

}  // namespace

int64_t splitTouchingBones(const GrowthDomain& domain, RegionVolume& claim, const std::vector<BoneMarkers>& bones,
                           const SplitOptions& options) {
  const CtVolume& hu = *domain.hu;
  const VolumeGeometry& g = hu.geometry;
  std::vector<bool> in_group(size_t{kUnassigned} + 1, false);
  for (const BoneMarkers& b : bones) in_group[b.id] = true;
  std::vector<RegionId> before;
  std::vector<int64_t> members;
  std::vector<int> values;
  for (size_t v = 0; v < claim.voxels.size(); ++v)
    if (claim.voxels[v] != 0 && in_group[claim.voxels[v]]) {
      members.push_back(static_cast<int64_t>(v));
      before.push_back(claim.voxels[v]);
      values.push_back(hu.voxels[v]);
      claim.voxels[v] = kUnassigned;
    }
  if (members.empty()) return 0;
  // The group's median HU scales the valleys: a valley as deep as the median is
  // above the bone threshold costs barrier_factor times its length extra.
  std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
  const double depth_scale = std::max<double>(values[values.size() / 2] - domain.range.lower, 1.0);
  // Dark valleys (joint spaces, discs, the partial-volume bridge across a gap):
  // the black top-hat, closing minus HU, over the members' box.
  Index3 lo{INT64_MAX, INT64_MAX, INT64_MAX}, hi{-1, -1, -1};
  const int64_t gw = g.size[0], gh = g.size[1];
  for (int64_t v : members) {
    const Index3 p{v % gw, (v / gw) % gh, v / (gw * gh)};
    for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], p[a]), hi[a] = std::max(hi[a], p[a]);
  }
  Index3 reach, box_lo, box_size;
  for (int a = 0; a < 3; ++a) {
    reach[a] = std::max<int64_t>(1, static_cast<int64_t>(std::ceil(options.valley_radius_mm / g.spacing_mm[a])));
    box_lo[a] = std::max<int64_t>(0, lo[a] - reach[a]);
    box_size[a] = std::min<int64_t>(g.size[a] - 1, hi[a] + reach[a]) - box_lo[a] + 1;
  }
  auto boxOffset = [&](int64_t v) {
    const int64_t x = v % gw - box_lo[0], y = (v / gw) % gh - box_lo[1], z = v / (gw * gh) - box_lo[2];
    return static_cast<size_t>((z * box_size[1] + y) * box_size[0] + x);
  };
  std::vector<int> closing(static_cast<size_t>(box_size[0] * box_size[1] * box_size[2]));
  for (int64_t z = 0; z < box_size[2]; ++z)
    for (int64_t y = 0; y < box_size[1]; ++y)
      for (int64_t x = 0; x < box_size[0]; ++x)
        closing[static_cast<size_t>((z * box_size[1] + y) * box_size[0] + x)] =
            hu.voxels[static_cast<size_t>(g.offset(x + box_lo[0], y + box_lo[1], z + box_lo[2]))];
  greyClosing(closing, box_size, reach);
  auto cost = [&](int64_t v) {
    const double tophat = std::max(0, closing[boxOffset(v)] - hu.voxels[static_cast<size_t>(v)]);
    return 1.0 + options.barrier_factor * tophat / depth_scale;
  };

  std::vector<float> arrival(closing.size(), std::numeric_limits<float>::infinity());  // by box offset
  using Entry = std::pair<float, int64_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
  std::vector<RegionId> owner(closing.size(), 0);
  for (const BoneMarkers& b : bones)
    for (int64_t s : b.seeds) {
      if (s < 0 || s >= static_cast<int64_t>(claim.voxels.size()) || claim.voxels[static_cast<size_t>(s)] != kUnassigned)
        continue;
      if (arrival[boxOffset(s)] == 0) continue;
      arrival[boxOffset(s)] = 0;
      owner[boxOffset(s)] = b.id;
      queue.push({0.0f, s});
    }
  const int64_t w = g.size[0], h = g.size[1];
  while (!queue.empty()) {
    const auto [t, v] = queue.top();
    queue.pop();
    if (claim.voxels[static_cast<size_t>(v)] != kUnassigned || t > arrival[boxOffset(v)]) continue;
    const RegionId id = owner[boxOffset(v)];
    claim.voxels[static_cast<size_t>(v)] = id;
    const int64_t x = v % w, y = (v / w) % h, z = v / (w * h);
    forEachGrowthNeighbour(g, domain.window, v, [&](int64_t n) {
      if (claim.voxels[static_cast<size_t>(n)] != kUnassigned) return;
      const int64_t nx = n % w, ny = (n / w) % h, nz = n / (w * h);
      const double dx = (nx - x) * g.spacing_mm[0], dy = (ny - y) * g.spacing_mm[1], dz = (nz - z) * g.spacing_mm[2];
      const float tn = static_cast<float>(t + std::sqrt(dx * dx + dy * dy + dz * dz) * cost(n));
      if (tn < arrival[boxOffset(n)]) {
        arrival[boxOffset(n)] = tn;
        owner[boxOffset(n)] = id;
        queue.push({tn, n});
      }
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
