#include "segmentation/TouchingBones.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <queue>

#include "common/DistanceTransform.h"
#include "segmentation/GreyMorphology.h"
#include "segmentation/ThinContacts.h"

namespace osteon::segmentation {
namespace {

constexpr RegionId kUnassigned = std::numeric_limits<RegionId>::max();

// Each bone's seeds, and every voxel of a core beyond the group's thin contacts
// that holds seeds of that bone and of no other. A bone is thick where no
// neighbour reaches, so its front starts all over its own core and only the
// contacts are contested: a few seeds on one side of a tibia no longer lose the
// far side of its cortex to a fibula whose seed lies by the joint. A core with
// the seeds of several bones, or none, is left to the fronts.
std::vector<BoneMarkers> withCoresOfOneBone(const VolumeGeometry& g, const std::vector<int64_t>& members,
                                            const RegionVolume& claim, const std::vector<BoneMarkers>& bones,
                                            const SplitOptions& options) {
  std::vector<BoneMarkers> starts = bones;
  const std::vector<std::vector<int64_t>> cores =
      coresBeyondThinContacts(g, members, options.core_depth_mm, options.min_core_voxels);
  if (cores.empty()) return starts;
  std::vector<std::pair<int64_t, size_t>> core_of;  // (voxel, core), sorted
  for (size_t c = 0; c < cores.size(); ++c)
    for (int64_t v : cores[c]) core_of.emplace_back(v, c);
  std::sort(core_of.begin(), core_of.end());
  std::vector<std::vector<size_t>> bones_in(cores.size());
  for (size_t b = 0; b < bones.size(); ++b)
    for (int64_t s : bones[b].seeds) {
      if (s < 0 || s >= static_cast<int64_t>(claim.voxels.size()) ||
          claim.voxels[static_cast<size_t>(s)] != kUnassigned)
        continue;
      const auto at = std::lower_bound(core_of.begin(), core_of.end(), std::pair<int64_t, size_t>{s, 0});
      if (at == core_of.end() || at->first != s) continue;
      std::vector<size_t>& in = bones_in[at->second];
      if (std::find(in.begin(), in.end(), b) == in.end()) in.push_back(b);
    }
  for (size_t c = 0; c < cores.size(); ++c)
    if (bones_in[c].size() == 1) {
      std::vector<int64_t>& seeds = starts[bones_in[c].front()].seeds;
      seeds.insert(seeds.end(), cores[c].begin(), cores[c].end());
    }
  return starts;
}

// Fronts run slower where the bone is thin: each step's cost is multiplied by
// (the members' median depth / the depth here)^thickness_weight, the depth being
// the distance to the members' outside (the factor clamped to 0.5 .. 100), so bones meet where
// the bone between their seeds is thinnest (a joint's partial-volume bridge, a
// rib's head on its vertebra) rather than halfway between the seeds.
void slowWhereThin(const VolumeGeometry& g, const std::vector<int64_t>& members, const ValuesInBox& box,
                   const SplitOptions& options, std::vector<float>& cost_per_mm) {
  auto boxOffset = [&](int64_t v) { return box.offsetOf(g.indexOf(v)); };
  VolumeGeometry box_grid = g;
  box_grid.size = box.size;
  Volume<uint8_t> in_box(box_grid, 0);
  for (int64_t v : members) in_box.voxels[boxOffset(v)] = 1;
  const std::vector<float> depth2 = squaredDistanceToOutside(in_box);
  std::vector<float> depths;
  depths.reserve(members.size());
  for (int64_t v : members) depths.push_back(std::sqrt(depth2[boxOffset(v)]));
  std::nth_element(depths.begin(), depths.begin() + static_cast<std::ptrdiff_t>(depths.size() / 2), depths.end());
  const double median = std::max<double>(depths[depths.size() / 2], 1e-3);
  const double thinnest = 0.5 * std::min({g.spacing_mm[0], g.spacing_mm[1], g.spacing_mm[2]});
  for (int64_t v : members) {
    const double depth = std::max<double>(std::sqrt(depth2[boxOffset(v)]), thinnest);
    cost_per_mm[boxOffset(v)] *=
        static_cast<float>(std::clamp(std::pow(median / depth, options.thickness_weight), 0.5, 100.0));
  }
}

// The cost per mm of stepping into each voxel of the members' box (grown by the
// valley radius): dark valleys (joint spaces, discs, the partial-volume bridge
// across a gap) cost more, thin bone too when asked. `values`: the members' HU.
struct CostField {
  ValuesInBox box;  // its values are gone: only the box's geometry stays
  std::vector<float> cost_per_mm;
};
CostField valleyCosts(const GrowthDomain& domain, const std::vector<int64_t>& members, std::vector<int> values,
                      const SplitOptions& options) {
  const CtVolume& hu = *domain.hu;
  const VolumeGeometry& g = hu.geometry;
  // The group's median HU scales the valleys: a valley as deep as the median is
  // above the bone threshold costs barrier_factor times its length extra.
  std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
  const double depth_scale = std::max<double>(values[values.size() / 2] - domain.range.lower, 1.0);
  // Dark valleys (joint spaces, discs, the partial-volume bridge across a gap):
  // the black top-hat, closing minus HU, over the members' box; from it the
  // cost per mm of stepping into each voxel of the box.
  Index3 reach;
  for (int a = 0; a < 3; ++a)
    reach[a] = std::max<int64_t>(1, static_cast<int64_t>(std::ceil(options.valley_radius_mm / g.spacing_mm[a])));
  ValuesInBox closing = valuesInBox(hu, boundingBox(g, members).grownBy(reach));
  greyClosing(closing.values, closing.size, reach);
  auto boxOffset = [&](int64_t v) { return closing.offsetOf(g.indexOf(v)); };
  // Noise and trabecular texture dig shallow valleys everywhere (60 HU noise in a
  // dim low-dose bone: as deep as the joint's); only what is deeper than the
  // members' median valley slows the fronts, or a seed deep in a bone would lose
  // its own cortex to a neighbour's front running along it.
  for (size_t m = 0; m < members.size(); ++m)
    values[m] = std::max(0, closing.values[boxOffset(members[m])] - hu.voxels[static_cast<size_t>(members[m])]);
  std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
  const int texture = values[values.size() / 2];
  std::vector<float> cost_per_mm(closing.values.size());
  for (int64_t z = closing.box.lo[2]; z <= closing.box.hi[2]; ++z)
    for (int64_t y = closing.box.lo[1]; y <= closing.box.hi[1]; ++y)
      for (int64_t x = closing.box.lo[0]; x <= closing.box.hi[0]; ++x) {
        const size_t b = closing.offsetOf({x, y, z});
        const double valley = std::max(0, closing.values[b] - hu.at(x, y, z) - texture);
        cost_per_mm[b] = static_cast<float>(1.0 + options.barrier_factor * valley / depth_scale);
      }
  closing.values = std::vector<int>();
  if (options.thickness_weight > 0) slowWhereThin(g, members, closing, options, cost_per_mm);
  return {std::move(closing), std::move(cost_per_mm)};
}

}  // namespace

int64_t splitTouchingBones(const GrowthDomain& domain, RegionVolume& claim, const std::vector<BoneMarkers>& bones,
                           const SplitOptions& options) {
  assert(options.valley_radius_mm > 0 && options.barrier_factor >= 0);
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
  const CostField field = valleyCosts(domain, members, std::move(values), options);
  const ValuesInBox& closing = field.box;
  const std::vector<float>& cost_per_mm = field.cost_per_mm;
  auto boxOffset = [&](int64_t v) { return closing.offsetOf(g.indexOf(v)); };

  const std::vector<BoneMarkers> starts =
      options.core_depth_mm > 0 ? withCoresOfOneBone(g, members, claim, bones, options) : bones;
  std::vector<float> arrival(cost_per_mm.size(), std::numeric_limits<float>::infinity());  // by box offset
  using Entry = std::pair<float, int64_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
  std::vector<RegionId> owner(cost_per_mm.size(), 0);
  for (const BoneMarkers& b : starts)
    for (int64_t s : b.seeds) {
      if (s < 0 || s >= static_cast<int64_t>(claim.voxels.size()) ||
          claim.voxels[static_cast<size_t>(s)] != kUnassigned)
        continue;
      if (arrival[boxOffset(s)] == 0) continue;
      arrival[boxOffset(s)] = 0;
      owner[boxOffset(s)] = b.id;
      queue.push({0.0f, s});
    }
  while (!queue.empty()) {
    const auto [t, v] = queue.top();
    queue.pop();
    if (claim.voxels[static_cast<size_t>(v)] != kUnassigned || t > arrival[boxOffset(v)]) continue;
    const RegionId id = owner[boxOffset(v)];
    claim.voxels[static_cast<size_t>(v)] = id;
    const Index3 at = g.indexOf(v);
    forEachGrowthNeighbour(g, domain.window, v, [&](int64_t n) {
      if (claim.voxels[static_cast<size_t>(n)] != kUnassigned) return;
      const Index3 to = g.indexOf(n);
      const double dx = (to[0] - at[0]) * g.spacing_mm[0], dy = (to[1] - at[1]) * g.spacing_mm[1],
                   dz = (to[2] - at[2]) * g.spacing_mm[2];
      const size_t b = boxOffset(n);
      const float tn = static_cast<float>(t + std::sqrt(dx * dx + dy * dy + dz * dz) * cost_per_mm[b]);
      if (tn < arrival[b]) {
        arrival[b] = tn;
        owner[b] = id;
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
