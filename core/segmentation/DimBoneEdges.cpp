#include "segmentation/DimBoneEdges.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <vector>

#include "common/FaceNeighbours.h"
#include "segmentation/GreyMorphology.h"

namespace osteon::segmentation {
namespace {

// Dim bone lies beside the bright: how far beyond the box of all regions it is
// looked for, mm (a vertebral body reaches about this far in front of the part of
// its rim a fixed threshold keeps).
constexpr double kSearchMarginMm = 20.0;

IndexBox claimedBox(const RegionVolume& claim) {
  IndexBox claimed;
  for (size_t v = 0; v < claim.voxels.size(); ++v)
    if (claim.voxels[v] != 0) claimed.include(claim.geometry.indexOf(static_cast<int64_t>(v)));
  return claimed;
}

Index3 reachInVoxels(const VolumeGeometry& g, double reach_mm) {
  Index3 reach;
  for (int a = 0; a < 3; ++a) reach[a] = std::max<int64_t>(1, std::lround(reach_mm / g.spacing_mm[a]));
  return reach;
}

// The brightest voxel within reach, over `box`.
ValuesInBox localMaximum(const CtVolume& hu, const IndexBox& box, const Index3& reach) {
  ValuesInBox local_max = valuesInBox(hu, box);
  for (int a = 0; a < 3; ++a) slidingExtremum(local_max.values, local_max.size, a, reach[a], true);
  return local_max;
}

// The brightest voxel within reach, over the claimed box and the margin the
// dim edges are looked for in.
ValuesInBox searchedLocalMaximum(const CtVolume& hu, const IndexBox& claimed, const DimEdgeOptions& options) {
  const VolumeGeometry& g = hu.geometry;
  const Index3 reach = reachInVoxels(g, options.reach_mm);
  Index3 margin;
  for (int a = 0; a < 3; ++a) margin[a] = reach[a] + std::lround(kSearchMarginMm / g.spacing_mm[a]);
  return localMaximum(hu, claimed.grownBy(margin), reach);
}

int64_t growWith(const GrowthDomain& domain, RegionVolume& claim, const DimEdgeOptions& options,
                 const ValuesInBox& local_max) {
  const CtVolume& hu = *domain.hu;
  const VolumeGeometry& g = hu.geometry;
  const IndexBox& box = local_max.box;

  auto joins = [&](int64_t v) {
    const size_t n = static_cast<size_t>(v);
    if (claim.voxels[n] != 0 || (domain.allowed && domain.allowed->voxels[n] == 0)) return false;
    const Index3 i = g.indexOf(v);
    if (!box.contains(i)) return false;
    const double value = hu.voxels[n];
    if (value > domain.range.upper || value < options.floor_hu) return false;
    return value >= domain.range.lower || 2.0 * value >= options.soft_tissue_hu + local_max.at(i);
  };
  // In-slice first, then across slices: within a slice a bone's dim parts meet
  // its own bright ones (a vertebral body its pedicles); across slices the
  // neighbour across the disc could arrive first through the endplates' partial volume.
  int64_t added = 0;
  for (const bool across_slices : {false, true}) {
    std::vector<int64_t> front;
    for (int64_t z = box.lo[2]; z <= box.hi[2]; ++z)
      for (int64_t y = box.lo[1]; y <= box.hi[1]; ++y)
        for (int64_t x = box.lo[0]; x <= box.hi[0]; ++x) {
          const int64_t v = g.offset(x, y, z);
          if (claim.voxels[static_cast<size_t>(v)] != 0) front.push_back(v);
        }
    for (size_t n = 0; n < front.size(); ++n) {
      const int64_t v = front[n];
      forEachFaceNeighbour(g, v, [&](int64_t q, int axis) {
        if ((axis == 2 && !across_slices) || !joins(q)) return;
        claim.voxels[static_cast<size_t>(q)] = claim.voxels[static_cast<size_t>(v)];
        front.push_back(q);
        ++added;
      });
    }
  }
  return added;
}

// Every claimed voxel lies in local_max's box.
int64_t trimWith(const CtVolume& hu, RegionVolume& claim, const DimEdgeOptions& options, const ValuesInBox& local_max) {
  const VolumeGeometry& g = hu.geometry;
  const IndexBox claimed = claimedBox(claim);
  if (claimed.empty()) return 0;
  auto belowHalfMaximum = [&](int64_t v) {
    const double value = hu.voxels[static_cast<size_t>(v)];
    return value >= options.keep_below_hu && 2.0 * value < options.soft_tissue_hu + local_max.at(g.indexOf(v));
  };
  // Breadth first from the surface inwards, through voxels below their
  // half-maximum only: bone behind a cortex above it is never reached. A voxel
  // goes only when all of it lies within the trim depth: a 3 mm voxel straddling
  // the edge is no partial-volume layer to peel but the bone's own outline.
  std::vector<int64_t> front;
  std::vector<float> inner_side_mm;  // how deep the voxel's inner side lies
  std::vector<uint8_t> queued(claim.voxels.size(), 0);
  for (int64_t z = claimed.lo[2]; z <= claimed.hi[2]; ++z)
    for (int64_t y = claimed.lo[1]; y <= claimed.hi[1]; ++y)
      for (int64_t x = claimed.lo[0]; x <= claimed.hi[0]; ++x) {
        const int64_t v = g.offset(x, y, z);
        if (claim.voxels[static_cast<size_t>(v)] == 0 || !belowHalfMaximum(v)) continue;
        double thinnest = options.trim_depth_mm + 1;
        forEachFaceNeighbour(g, v, [&](int64_t u, int axis) {  // beyond the scan's border the bone goes on
          if (claim.voxels[static_cast<size_t>(u)] == 0) thinnest = std::min(thinnest, g.spacing_mm[axis]);
        });
        if (thinnest > options.trim_depth_mm) continue;
        front.push_back(v);
        inner_side_mm.push_back(static_cast<float>(thinnest));
        queued[static_cast<size_t>(v)] = 1;
      }
  for (size_t n = 0; n < front.size(); ++n) {
    const int64_t v = front[n];
    const RegionId id = claim.voxels[static_cast<size_t>(v)];
    forEachFaceNeighbour(g, v, [&](int64_t u, int axis) {
      const float depth = inner_side_mm[n] + static_cast<float>(g.spacing_mm[axis]);
      if (queued[static_cast<size_t>(u)] || claim.voxels[static_cast<size_t>(u)] != id ||
          depth > options.trim_depth_mm || !belowHalfMaximum(u))
        return;
      queued[static_cast<size_t>(u)] = 1;
      front.push_back(u);
      inner_side_mm.push_back(depth);
    });
  }
  for (int64_t v : front) claim.voxels[static_cast<size_t>(v)] = 0;
  return static_cast<int64_t>(front.size());
}

}  // namespace

int64_t growDimBoneEdges(const GrowthDomain& domain, RegionVolume& claim, const DimEdgeOptions& options) {
  assert(options.reach_mm >= 0);
  const IndexBox claimed = claimedBox(claim);
  if (claimed.empty()) return 0;
  return growWith(domain, claim, options, searchedLocalMaximum(*domain.hu, claimed, options));
}

int64_t trimBrightBoneEdges(const CtVolume& hu, RegionVolume& claim, const DimEdgeOptions& options) {
  assert(options.reach_mm >= 0);
  const IndexBox claimed = claimedBox(claim);
  if (claimed.empty()) return 0;
  const Index3 reach = reachInVoxels(hu.geometry, options.reach_mm);
  return trimWith(hu, claim, options, localMaximum(hu, claimed.grownBy(reach), reach));
}

EdgeFit fitBoneEdges(const GrowthDomain& domain, RegionVolume& claim, const DimEdgeOptions& options) {
  assert(options.reach_mm >= 0);
  const IndexBox claimed = claimedBox(claim);
  if (claimed.empty()) return {};
  const ValuesInBox local_max = searchedLocalMaximum(*domain.hu, claimed, options);
  EdgeFit fit;
  fit.added = growWith(domain, claim, options, local_max);  // stays within local_max's box
  fit.trimmed = trimWith(*domain.hu, claim, options, local_max);
  return fit;
}

}  // namespace osteon::segmentation
