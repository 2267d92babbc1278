#include "segmentation/SeedGrouping.h"

#include <limits>

#include "segmentation/SeedPropagation.h"
#include "segmentation/ThinContacts.h"

namespace osteon::segmentation {
namespace {

// The pieces of `group` (voxel offsets) at `level`, each given as its voxels;
// only pieces of at least min_voxels. `allowed` is 1 exactly on the group and
// `scratch` is zero, and both are left so.
std::vector<std::vector<int64_t>> piecesAtLevel(const CtVolume& smoothed, const std::vector<int64_t>& group,
                                                Volume<uint8_t>& allowed, RegionVolume& scratch, int level,
                                                const SegmentationParams& params, double min_voxels) {
  GrowthDomain domain;
  domain.hu = &smoothed;
  domain.allowed = &allowed;
  domain.range = {level, params.cortical_hu.upper};
  domain.window = params.propagation_window;
  std::vector<int64_t> sizes{0};
  for (int64_t v : group) {
    if (scratch.voxels[static_cast<size_t>(v)] != 0 || !domain.qualifies(v)) continue;
    if (sizes.size() > std::numeric_limits<RegionId>::max()) break;  // crumbled: no clean split here
    sizes.push_back(propagateSeeds(domain, scratch, {v}, static_cast<RegionId>(sizes.size())).voxels);
  }
  std::vector<int64_t> piece_of(sizes.size(), -1);
  std::vector<std::vector<int64_t>> pieces;
  for (size_t id = 1; id < sizes.size(); ++id)
    if (static_cast<double>(sizes[id]) >= min_voxels) {
      piece_of[id] = static_cast<int64_t>(pieces.size());
      pieces.emplace_back();
    }
  for (int64_t v : group) {
    RegionId& s = scratch.voxels[static_cast<size_t>(v)];
    if (s != 0 && piece_of[s] >= 0) pieces[static_cast<size_t>(piece_of[s])].push_back(v);
    s = 0;
  }
  return pieces;
}

}  // namespace

SeedGrouping groupSeedsIntoBones(const CtVolume& smoothed, const std::vector<CandidateSeed>& seeds,
                                 const Volume<uint8_t>& kept_regions, const SegmentationParams& params) {
  const VolumeGeometry& g = smoothed.geometry;
  GrowthDomain cortical;
  cortical.hu = &smoothed;
  cortical.allowed = &kept_regions;
  cortical.range = params.cortical_hu;
  cortical.window = params.propagation_window;
  const double min_voxels = params.auto_min_bone_volume_ml * 1000.0 / g.voxelVolumeMm3();

  // Groups by connectivity; group ids past 65535 would not fit, so the rarest
  // case (that many separate groups) just stops adding groups.
  RegionVolume groups(g);
  SeedGrouping result;
  std::vector<int64_t> bone_of_group{-1};  // by group id; -1 = dropped as too small
  for (const CandidateSeed& seed : seeds) {
    const int64_t v = g.offset(seed.voxel[0], seed.voxel[1], seed.voxel[2]);
    const RegionId owner = groups.voxels[static_cast<size_t>(v)];
    if (owner != 0) {
      if (bone_of_group[owner] >= 0) result.bones[static_cast<size_t>(bone_of_group[owner])].markers.push_back(v);
      continue;
    }
    if (bone_of_group.size() > std::numeric_limits<RegionId>::max()) break;
    const RegionId id = static_cast<RegionId>(bone_of_group.size());
    const PropagationResult grown = propagateSeeds(cortical, groups, {v}, id);
    if (static_cast<double>(grown.voxels) < min_voxels) {
      bone_of_group.push_back(-1);
      ++result.dropped;
      continue;
    }
    bone_of_group.push_back(static_cast<int64_t>(result.bones.size()));
    result.bones.push_back({{v}});
  }

  // Touching bones: each group's voxels looked at with a rising threshold, then,
  // if that does not take it apart, for cores beyond thin contacts.
  if (params.auto_split_max_hu <= params.cortical_hu.lower && params.touching_core_depth_mm <= 0) return result;
  std::vector<std::vector<int64_t>> members(result.bones.size());
  for (size_t v = 0; v < groups.voxels.size(); ++v) {
    const RegionId id = groups.voxels[v];
    if (id != 0 && bone_of_group[id] >= 0)
      members[static_cast<size_t>(bone_of_group[id])].push_back(static_cast<int64_t>(v));
  }
  groups = RegionVolume();
  Volume<uint8_t> allowed(g, 0);
  RegionVolume scratch(g);
  std::vector<SeedGroup> bones;
  for (size_t b = 0; b < members.size(); ++b) {
    for (int64_t v : members[b]) allowed.voxels[static_cast<size_t>(v)] = 1;
    std::vector<std::vector<int64_t>> pieces;
    for (int level = params.cortical_hu.lower + params.auto_split_step_hu; level <= params.auto_split_max_hu;
         level += params.auto_split_step_hu) {
      pieces = piecesAtLevel(smoothed, members[b], allowed, scratch, level, params, min_voxels);
      if (pieces.size() >= 2) break;
    }
    for (int64_t v : members[b]) allowed.voxels[static_cast<size_t>(v)] = 0;
    if (pieces.size() < 2 && params.touching_core_depth_mm > 0)
      pieces = coresBeyondThinContacts(g, members[b], params.touching_core_depth_mm, min_voxels);
    if (pieces.size() >= 2) {
      ++result.split;
      for (std::vector<int64_t>& piece : pieces) bones.push_back({std::move(piece)});
    } else {
      bones.push_back(std::move(result.bones[b]));
    }
  }
  result.bones = std::move(bones);
  return result;
}

}  // namespace osteon::segmentation
