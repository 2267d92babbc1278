#pragma once
// The click budget: how many corrections a user needs until each bone is right.
// A simulated user works through a studio session (studio::StudioSession, the
// actions a window or a script would perform): one interior click per bone and a
// segment, then corrections, each at the deepest point of the largest 3D error
// region of the worst bone:
//   - a region the bone misses: a seed there and a segment while the labels are
//     as the last segment left them and the CT there is at least the bone
//     threshold;
//   - a layer about a voxel deep (the outline off all round): the bone's
//     threshold or margin, the best of a few previewed;
//   - another region the bone misses: a paint dab of the bone as wide as the
//     region is deep there;
//   - a region the bone has and should not: when it is a piece of its own that
//     the reference gives to another bone, assign_piece to that bone; else a
//     dab as deep as the region, erasing, or painting the bone the reference
//     names there.
// The reference is read only to place those clicks and to score them
// (docs/benchmarks.md: the protocol).

#include <map>
#include <string>
#include <vector>

#include "common/Expected.h"
#include "common/Progress.h"
#include "evaluation/ReferenceCase.h"
#include "formats/StudioScript.h"
#include "segmentation/Segmenter.h"

namespace osteon::evaluation {

struct ClickBudgetOptions {
  int corrections_per_bone = 5;  // at most this many corrections of each bone, >= 0
  double goal_dice = 0.90;       // a bone at or above this Dice gets no more corrections
};

struct SimulatedCorrection {
  std::string bone;                            // the bone corrected (the worst then)
  bool missed = false;                         // the region was missed (else: labelled wrongly as the bone)
  int64_t region_voxels = 0;                   // the error region's size
  std::vector<formats::StudioAction> actions;  // what the user did, in order (a seed and a segment: two)
  std::vector<std::string> said;               // the session's summary of each, or "refused: " and its error
  double dice_before = 0, dice_after = 0;      // the bone's
};

struct ClickBudgetResult {
  // Each bone's Dice after its first click and segment, then after each of its
  // corrections; bones the session could not grow have 0.
  std::map<std::string, std::vector<double>> dice;
  std::map<std::string, double> final_dice;  // every bone's Dice at the end (corrections of others move it)
  std::vector<SimulatedCorrection> corrections;
};

// The first click of each bone is its first interior seed in `reference`, or,
// when the case has none, the deepest voxel of its reference label. Refused when
// the session cannot open or the first segment fails.
Expected<ClickBudgetResult> runClickBudget(const ReferenceCase& reference,
                                           const segmentation::SegmentationParams& params,
                                           const ClickBudgetOptions& options, const ProgressFn& progress = {});

}  // namespace osteon::evaluation
