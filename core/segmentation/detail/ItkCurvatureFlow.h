#pragma once
// ITK's curvature-flow filters on a float buffer. The segmentation's only ITK
// code, in a translation unit of its own: the sanitized build leaves it
// uninstrumented (ITK's filter loops are ITK's code, as its libraries are) while
// the conversions and the slice loop around it (Smoothing.cpp) stay checked.

#include <cstdint>

#include "segmentation/SegmentationParams.h"

namespace osteon::segmentation::detail {

// Smooths `in` (dims = 2 or 3; size and spacing_mm give dims values, x fastest)
// into `out` of the same length with `time_step`. work_units 0 = ITK's default.
// Throws what ITK throws.
void runItkCurvatureFlow(const float* in, float* out, unsigned dims, const int64_t* size, const double* spacing_mm,
                         const SmoothingParams& params, double time_step, unsigned work_units);

}  // namespace osteon::segmentation::detail
