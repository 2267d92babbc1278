#pragma once
// Where the patient is: bones are only looked for inside the body, so the scanner
// table, the cushions and anything else outside the patient never get a label.

#include "common/Progress.h"
#include "common/Volume.h"

namespace osteon::segmentation {

// Per slice, the largest 8-connected area of pixels above `threshold_hu`, with
// every hole in it (lungs, bowel gas) filled. 1 = body, 0 = outside.
Volume<uint8_t> bodyMask(const CtVolume& ct, int threshold_hu, const ProgressFn& progress = {});

}  // namespace osteon::segmentation
