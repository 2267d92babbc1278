#pragma once
// Stage 5b: a bone's edge at its local half-maximum, both ways. Where the
// cortex is dim (3 mm partial volume, low dose, osteoporosis), a fixed threshold
// cuts the bone short: a vertebral body whose rim reads 300–500 HU keeps only
// its arch. Each voxel below the bone threshold is judged against its own
// neighbourhood, as a local adaptive threshold does (Kang, Engelke, Kalender,
// IEEE TMI 22(5), 2003): it is on the bone's side of the edge when it is
// brighter than halfway between soft tissue and the brightest voxel within
// reach. Voxels so judged join the bone they touch. Soft tissue beside bright
// cortex (a contrast vessel, cartilage, muscle) is below its own half-maximum,
// so growth does not cross into it. And where the threshold lies below the
// half-maximum, the outer voxels under it leave the bone.

#include <cstdint>
#include <limits>

#include "segmentation/SeedPropagation.h"

namespace osteon::segmentation {

// Each stage asserts reach_mm >= 0.
struct DimEdgeOptions {
  double soft_tissue_hu = 40;  // the body's soft-tissue level
  double floor_hu = 270;       // never below this: fat, fluid and the canal stay out
  double reach_mm = 3;         // the neighbourhood's half-width along every axis (at least one voxel)
  double trim_depth_mm = 1.0;  // the trim reaches this deep below the surface
  // The trim leaves voxels below this HU: a filled bone's marrow is its interior,
  // not the partial-volume layer of its outline, however dim.
  double keep_below_hu = -std::numeric_limits<double>::infinity();
};

// Grows every region of `claim` into the unclaimed voxels of the domain (the body
// mask) at or above floor_hu that are either in domain.range (bright islands the
// threshold growth could not reach) or at least halfway between soft tissue and
// their neighbourhood's maximum; face-connected, breadth first from all regions
// at once, so a voxel goes to the region that reaches it first. Returns the
// voxels added.
int64_t growDimBoneEdges(const GrowthDomain& domain, RegionVolume& claim, const DimEdgeOptions& options);

// The other side of the same edge: where the threshold lies below the local
// half-maximum (a low-dose scan's histogram threshold, a fixed one under a bright
// cortex), a bone's outer voxels below it are soft tissue's side of the edge and
// leave the bone, up to trim_depth_mm deep: the partial-volume layer of a CT's
// point spread, not a cortex broken open to the trabecular bone behind it; voxels
// below keep_below_hu stay. floor_hu is not used. Returns the voxels removed.
int64_t trimBrightBoneEdges(const CtVolume& hu, RegionVolume& claim, const DimEdgeOptions& options);

// Both, in that order, with one neighbourhood maximum for the two.
struct EdgeFit {
  int64_t added = 0, trimmed = 0;
};
EdgeFit fitBoneEdges(const GrowthDomain& domain, RegionVolume& claim, const DimEdgeOptions& options);

}  // namespace osteon::segmentation
