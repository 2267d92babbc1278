#pragma once
// Separable Gaussian blur of a float volume, standing in for a CT scanner's
// point-spread function (partial-volume effect).

#include <vector>

#include "common/Volume.h"

namespace osteon::phantom {

// Blurs `values` (laid out on `geometry`) in place with a Gaussian of sigma_mm
// along every axis; edges are clamped. sigma_mm <= 0 leaves the values as they are.
void gaussianBlur(std::vector<float>& values, const VolumeGeometry& geometry, double sigma_mm);

}  // namespace osteon::phantom
