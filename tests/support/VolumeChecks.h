#pragma once
// Measurements on label volumes for tests: components, gaps, overlap.

#include <cstdint>
#include <vector>

#include "common/Pose.h"
#include "common/Volume.h"

namespace osteon::test {

// Number of 6-connected components of the voxels where mask(value) is true.
template <class T, class Mask>
int64_t countComponents(const Volume<T>& volume, Mask mask);

// Smallest distance in mm between the centre of a voxel of label a and the centre
// of a voxel of label b (brute force over a grid of boundary voxels). The tissue
// gap between the two bones is about this minus one voxel.
double minimumGapMm(const LabelImage& labels, uint8_t a, uint8_t b);

// Labels each 6-connected component where mask is true; returns per-voxel ids
// (0 = not in mask) and the number of components.
std::vector<int32_t> labelComponents(const VolumeGeometry& g, const std::vector<bool>& mask, int32_t& count);

// Dice overlap of label la in a with label lb in b (same grid): 2|A∩B| / (|A| + |B|).
double dice(const LabelImage& a, uint8_t la, const LabelImage& b, uint8_t lb);

// Enclosed cavities of a label: 6-connected components of the voxels that are not
// `label` and do not touch the volume's border.
int64_t countCavities(const LabelImage& labels, uint8_t label);

// The part of `labels` around one label: its bounding box grown by one voxel
// (clamped to the volume), the label's voxels 1, everything else 0. Components
// and cavities of the label are the same in the crop as in the whole volume.
LabelImage cropAroundLabel(const LabelImage& labels, uint8_t label);

// A piece of a broken bone and the pose that puts it back where it broke off.
struct PieceReduction {
  uint8_t label;
  Pose reduction;
};

// The broken bone put back together: every voxel that is `bone` in `broken`, or
// that a piece's reduction carries one of the piece's voxels to (nearest
// voxel), against `whole` in `intact` (same grid): Dice.
double reducedDice(const LabelImage& broken, uint8_t bone, const std::vector<PieceReduction>& pieces,
                   const LabelImage& intact, uint8_t whole);

template <class T, class Mask>
int64_t countComponents(const Volume<T>& volume, Mask mask) {
  std::vector<bool> m(volume.voxels.size());
  for (size_t i = 0; i < m.size(); ++i) m[i] = mask(volume.voxels[i]);
  int32_t count = 0;
  labelComponents(volume.geometry, m, count);
  return count;
}

}  // namespace osteon::test
