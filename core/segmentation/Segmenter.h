#pragma once
// CT → labelled volume of separate, filled bones: the whole pipeline.
//
//   smoothing → body mask → [--auto: seed search → grouping] → region growing
//   with seed propagation → splitting of bones that touch → contours and filling
//   of external contours → one piece per bone, cavities filled → labels

#include <optional>
#include <string>
#include <vector>

#include "common/BoneSeeds.h"
#include "common/Expected.h"
#include "common/LabelTable.h"
#include "common/Progress.h"
#include "segmentation/ScanThresholds.h"
#include "segmentation/SeedSearch.h"
#include "segmentation/SegmentationParams.h"

namespace osteon::segmentation {

struct StageTiming {
  std::string stage;
  double seconds = 0;
};

// The CT made ready for seeds and growth.
struct PreparedCt {
  CtVolume smoothed;
  std::optional<Volume<uint8_t>> body;       // when params.restrict_to_body
  std::optional<ScanThresholds> thresholds;  // unless thresholds are fixed, when the scan shows bone
  std::vector<StageTiming> timings;
};

struct BoneSummary {
  uint8_t label = 0;
  std::string name;
  int64_t voxels = 0;
  double volume_ml = 0;
  Vec3 min_lps_mm{0, 0, 0}, max_lps_mm{0, 0, 0};  // bounding box of its voxel centres
  int64_t first_slice = 0, last_slice = 0;        // k range
  int64_t slices = 0;                             // slices holding at least one voxel
  int64_t seeds = 0;                              // seeds it grew from
  std::vector<std::string> flags;                 // what looks wrong (BoneChecks.h); empty = nothing
};

struct SegmentationResult {
  LabelledVolume labels;
  std::vector<BoneSummary> bones;  // in label order
  std::vector<std::string> warnings;
  std::vector<std::string> failed_bones;  // bones none of whose seeds lay in or on bone: written empty
  std::vector<std::string> notes;         // what was decided for the user's input (a seed moved onto its cortex)
  std::vector<StageTiming> timings;       // every stage run, in order
  int64_t candidate_seeds = 0;            // --auto: seeds the search found
  int64_t split_groups = 0;               // --auto: seed groups taken apart into several bones
  int64_t touching_groups = 0;            // groups of bones whose seeds reached one region
  int64_t voxels_reassigned = 0;          // voxels the split moved to another bone
  int64_t dim_edge_voxels = 0;            // voxels below the threshold that joined a bone (DimBoneEdges.h)
  int64_t trimmed_edge_voxels = 0;        // outer voxels above it but below their local half-maximum, removed
  HuRange bone_hu, cortical_hu;           // the thresholds used
  bool thresholds_from_scan = false;      // whether they are the scan's own (ScanThresholds.h)
};

// The parameters with the scan's own thresholds in place, when it has them.
SegmentationParams withScanThresholds(const PreparedCt& ct, const SegmentationParams& params);

Expected<PreparedCt> prepareCt(const CtVolume& ct, const SegmentationParams& params, const ProgressFn& progress = {});

// Bones from the user's seeds (LPS mm), one label per list in `bones` holding an
// accepted point, in order; candidate and discarded points (BoneSeeds::states) are no seeds.
// A seed off bone snaps to the brightest bone voxel within params.seed_snap_mm; a
// seed inside a bone (marrow, trabecular bone) starts from the cortex around it
// (SeedPlacement.h, noted in the result); any other seed is ignored with a
// warning, and a bone none of whose seeds is in or on bone is an error. A seed
// outside the body mask switches the mask off, with a warning.
Expected<SegmentationResult> segmentFromSeeds(const PreparedCt& ct, const std::vector<BoneSeeds>& bones,
                                              const SegmentationParams& params, const ProgressFn& progress = {});

// Bones from automatic seeds: seeds are grouped into bones by the 3D connectivity
// of their regions, groups smaller than params.auto_min_bone_volume_ml dropped,
// bones named bone-1, bone-2, … by decreasing volume.
Expected<SegmentationResult> segmentAutomatically(const PreparedCt& ct, const SegmentationParams& params,
                                                  const ProgressFn& progress = {});

// Every candidate seed of every slice (Algorithm 2), slices in parallel.
std::vector<CandidateSeed> findAllSeeds(const PreparedCt& ct, const SegmentationParams& params,
                                        Volume<uint8_t>* kept_regions = nullptr, const ProgressFn& progress = {});

}  // namespace osteon::segmentation
