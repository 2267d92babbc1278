#pragma once
// Where the patient is: bones are only looked for inside the body, so the scanner
// table, the cushions and anything else outside the patient never get a label.

#include "common/Progress.h"
#include "common/Volume.h"
#include "segmentation/SegmentationParams.h"

namespace osteon::segmentation {

// bodyMask asserts min_area_mm2 >= 0 and min_thickness_mm >= 0.
struct BodyMaskOptions {
  int threshold_hu = -300;       // body tissue is above this
  double min_area_mm2 = 300;     // smaller areas in a slice are not body (a cable, a tube)
  double min_thickness_mm = 10;  // an area must hold a disc this wide: thin shells (table, cushion skins) are not body
};

// Per slice, every 8-connected area of pixels above the threshold that is large
// and thick enough (both legs, an arm beside the trunk), with every hole in them
// (lungs, bowel gas, the gap between touching legs) filled. 1 = body, 0 = outside.
BodyMaskOptions bodyMaskOptions(const SegmentationParams& params);

Volume<uint8_t> bodyMask(const CtVolume& ct, const BodyMaskOptions& options, const ProgressFn& progress = {});

}  // namespace osteon::segmentation
