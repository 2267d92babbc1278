#pragma once
// Bone thresholds from the scan itself. Dose, reconstruction kernel, slice
// thickness and the patient's age move bone's HU a long way: a 3 mm abdominal CT
// shows vertebral bodies at 90–110 HU inside a 150–200 HU rim, a 0.35 mm knee CT
// a 1000–1900 HU cortex. A fixed 500 HU finds the second and nothing of the first.

#include <optional>
#include <string>

#include "common/Volume.h"

namespace osteon::segmentation {

struct ScanThresholds {
  double soft_tissue_hu = 0;         // the body's soft-tissue peak (mode within -30..150 HU)
  double soft_tissue_spread_hu = 0;  // its upper half-width at half maximum / 1.1774 (a sigma)
  double bright_bone_hu = 0;         // median of the body's voxels clearly (5 spreads) above soft tissue
  int bone_lower_hu = 0;             // soft + (bright − soft) / 2: half-maximum
  int cortical_lower_hu = 0;         // soft + (bright − soft) × 0.6

  std::string describe() const;
};

// From the histogram of the smoothed CT inside `body` (every voxel above -300 HU
// when null). Nothing when the body holds no soft-tissue peak or too little above
// it (under 0.1 % of the body) to tell bone from noise.
std::optional<ScanThresholds> estimateThresholds(const CtVolume& smoothed, const Volume<uint8_t>* body);

}  // namespace osteon::segmentation
