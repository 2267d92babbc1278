#include "segmentation/NearBrightBone.h"

#include <vector>

#include "common/DistanceTransform.h"

namespace osteon::segmentation {

Volume<uint8_t> nearBrightBone(const CtVolume& smoothed, double bright_hu, double reach_mm,
                               const Volume<uint8_t>* within) {
  Volume<uint8_t> mask(smoothed.geometry);
  for (size_t v = 0; v < mask.voxels.size(); ++v) mask.voxels[v] = smoothed.voxels[v] < bright_hu;
  const std::vector<float> to_bright = squaredDistanceToOutside(mask);
  const double reach2 = reach_mm * reach_mm;
  for (size_t v = 0; v < mask.voxels.size(); ++v)
    mask.voxels[v] = to_bright[v] <= reach2 && (!within || within->voxels[v] != 0);
  return mask;
}

}  // namespace osteon::segmentation
