#pragma once
// What differs between one scan and the next, applied to a labelled case so a
// segmentation method can be judged on it (the perturbation suite of
// bench/SegmentationPerturbations.cpp): intensities scaled and offset as
// scanners calibrate differently, noise at the scan's own level, the seeds
// clicked elsewhere inside their bones, another voxel size, a smaller field of
// view. The CT, its reference labels and its seeds change together.

#include <string>
#include <vector>

#include "evaluation/ReferenceCase.h"

namespace osteon::evaluation {

// HU × scale + offset, plus Gaussian noise of noise_sigma_hu when it is above 0
// (seeded, so a run is repeatable), rounded once and clamped to the CT's range;
// with nothing to change the CT stays as it is.
void changeIntensities(CtVolume& ct, double scale, double offset_hu, double noise_sigma_hu = 0,
                       unsigned noise_seed = 1);

// The scan's own noise, HU: from the differences of neighbouring voxels in soft
// tissue (-100..100 HU), their median absolute deviation over 0.6745 × √2.
double noiseSigmaHu(const CtVolume& ct);

// Every bone's seeds replaced by one random point of its reference label at
// least min_depth_mm inside it (or as deep as the bone allows when it is thinner),
// at least min_move_mm from where its first seed was when such a point exists.
ReferenceCase withSeedsMoved(const ReferenceCase& c, double min_depth_mm, double min_move_mm, unsigned seed);

// The box of every bone label with margin_mm around it, resampled onto an
// isotropic grid of spacing_mm (the CT trilinear, the labels nearest); the seeds
// keep their positions in mm.
ReferenceCase resampledAroundBones(const ReferenceCase& c, double spacing_mm, double margin_mm);

// One half of the case along `axis` (the lower or the upper), as a scan with a
// smaller field of view; bones whose seeds all fall outside are dropped.
ReferenceCase croppedToHalf(const ReferenceCase& c, int axis, bool upper);

}  // namespace osteon::evaluation
