#pragma once
// Stage 1: edge-preserving curvature-flow smoothing of the CT (ITK).

#include "common/Expected.h"
#include "common/Progress.h"
#include "common/Volume.h"
#include "segmentation/SegmentationParams.h"

namespace osteon::segmentation {

// Returns the smoothed CT, rounded back to int16 HU, on the same grid. Per-slice
// mode runs one single-threaded ITK filter per slice, slices spread over all
// cores; volume mode runs ITK's own multi-threaded 3D filter. Mode None or 0
// iterations returns a copy.
Expected<CtVolume> smoothCt(const CtVolume& ct, const SmoothingParams& params, const ProgressFn& progress = {});

}  // namespace osteon::segmentation
