#pragma once
// A finer grid for the 3D method on coarse scans. The contact between two bones
// (a joint space of 1–3 mm bridged by partial volume) is thinner than a 4 mm
// voxel, so on the scan's own grid every part of a thin bone is as deep as its
// contacts; interpolated onto a grid of at most working_spacing_mm, the
// contacts' partial volume falls below the threshold and they become thin.
// Voxels are split only into parts of at least working_spacing_mm: split
// further, a bone one voxel thick (a 3 mm rib) falls apart into pieces.

#include <cstdint>

#include "common/Volume.h"

namespace osteon::segmentation {

// Per axis, how many fine voxels one voxel of `g` becomes: as many whole parts as
// stay at least finest_mm wide (floor(spacing / finest_mm), at least 1); all 1
// when finest_mm is 0. A 4 mm voxel becomes two of 2 mm, a 3 mm one stays whole.
Index3 workingGridFactor(const VolumeGeometry& g, double finest_mm);

// Cubic (Catmull-Rom) interpolation of `ct` at the centres of a grid `factor` times finer
// (covering the same box: voxel centres shift by (factor − 1) / 2 fine voxels).
CtVolume upsampled(const CtVolume& ct, const Index3& factor);

// Each fine voxel takes the value of the coarse voxel it lies in.
Volume<uint8_t> upsampledNearest(const Volume<uint8_t>& mask, const Index3& factor);

// Each voxel of `inside` (the coarse grid) takes the most common non-zero id of
// its fine voxels (ties to the smaller id); one whose fine voxels are all 0 (a
// crest of bone thinner than the fine threshold keeps) takes the id of the
// nearest voxel that has one, through face-connected voxels of `inside`. Voxels
// outside `inside` are 0; a piece of `inside` with no id at all is left 0.
Volume<uint32_t> coarseIdsOf(const Volume<uint32_t>& fine, const Index3& factor, const Volume<uint8_t>& inside);

}  // namespace osteon::segmentation
