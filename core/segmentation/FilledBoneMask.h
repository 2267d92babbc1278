#pragma once
// The 3D method's bone: every voxel at or above the bone threshold, with the
// interior its cortex encloses (marrow and trabecular bone, however dim).

#include <cstdint>

#include "common/Volume.h"

namespace osteon::segmentation {

struct FilledMaskOptions {
  int threshold_hu = 500;      // bone from here (inclusive)
  double close_gaps_mm = 3.0;  // a cortex broken by gaps up to twice this still encloses its interior
  // A hole only the closing encloses is filled when its median HU is at least this
  // (trabecular bone behind a broken rim is; the spinal canal's cord is not).
  int min_hole_hu = 0;
};

struct FilledMask {
  Volume<uint8_t> inside;       // 1 = bone
  int64_t above_threshold = 0;  // voxels at or above the threshold
  int64_t filled = 0;           // voxels below it that the cortex encloses
};

// In each axial slice: the holes of the bone pixels, and the holes that closing
// them over ±close_gaps_mm encloses (when bright enough); then every voxel the
// bone encloses in both its coronal and its sagittal slice (an axial slice left
// open is closed across the other two axes), and last the cavities it encloses in
// 3D. `allowed` (may be null) limits where bone is looked for.
FilledMask filledBoneMask(const CtVolume& smoothed, const Volume<uint8_t>* allowed, const FilledMaskOptions& options);

}  // namespace osteon::segmentation
