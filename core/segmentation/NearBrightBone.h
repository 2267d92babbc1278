#pragma once
// At a scan's own thresholds the bone threshold sits low (116 HU on a 3 mm CT),
// and soft tissue that happens to read above it grows as bone: costal cartilage
// from the rib ends, organs with contrast. Bone has bright cortex near every part
// of it; such tissue does not. So at the scan's thresholds bones grow only near
// the scan's bright bone.

#include "common/Volume.h"

namespace osteon::segmentation {

// 1 where a voxel of `smoothed` at or above bright_hu lies within reach_mm (and,
// when `within` is given, where it is non-zero too), 0 elsewhere.
Volume<uint8_t> nearBrightBone(const CtVolume& smoothed, double bright_hu, double reach_mm,
                               const Volume<uint8_t>* within);

}  // namespace osteon::segmentation
