#pragma once
// How sure each voxel's label is. No threshold is exact: a bone's outline and
// the contacts between bones move when the threshold does. The segmentation is
// repeated with the bone threshold the run used moved down and up by delta_hu
// (fixed there), and each voxel counts the runs whose label agrees with the
// run's own. A voxel every run labels alike is certain; a gap at the threshold,
// a rim of partial volume, a contact the split could put either way are doubtful.
// The move is a share of the threshold's height above soft tissue, as scanners'
// calibrations differ by a share (the perturbation suite's HU × 0.9 and × 1.1):
// 50 HU would be a third of a 3 mm CT's 116 HU threshold and a tenth of 500.
// Then the seeds move, as another user clicks elsewhere in the same bone: each
// seed to the nearest point of its bone's label at least seed_move_mm (then
// twice that, …) away and 2 mm inside it; where the split between touching
// bones or the structure a seed picks depends on the click, voxels are doubtful.

#include <string>
#include <vector>

#include "common/Volume.h"
#include "segmentation/Segmenter.h"

namespace osteon::segmentation {

struct BoundaryConfidence {
  Volume<uint8_t> percent;  // per voxel: the share of the runs agreeing with the run's own label, 0..100
  struct Bone {
    std::string name;
    double score = 0;  // voxels every run gives the bone, over voxels any run gives it
  };
  std::vector<Bone> bones;  // in the run's label order
  int runs = 0;             // the run itself, the thresholds' and the seeds' moved ones
  int delta_hu = 0;         // how far the threshold moved each way
};

// `base` is the result of segmentFromSeeds(ct, bones, params); the moves are
// params.confidence's. A moved run that is refused counts as disagreeing wherever
// `base` labels a bone.
BoundaryConfidence boundaryConfidence(const PreparedCt& ct, const std::vector<BoneSeeds>& bones,
                                      const SegmentationParams& params, const SegmentationResult& base,
                                      const ProgressFn& progress = {});

}  // namespace osteon::segmentation
