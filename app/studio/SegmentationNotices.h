#pragma once
// What the last segmentation warned of, as the studio's panel lists it: every
// warning whole, and every bone's flags (BoneChecks.h: wide contact, reaches the
// scan's border, …), each with the bone it names and where that bone lies, so a
// click on it takes the user there.

#include <optional>
#include <string>
#include <vector>

#include "common/Vec3.h"
#include "segmentation/Segmenter.h"

namespace osteon::studio_app {

struct SegmentationNotice {
  std::string text;                   // whole, as `osteon segment` prints it
  std::string bone;                   // the bone it names; "" when none
  std::optional<Vec3> centre_lps_mm;  // the centre of that bone's box, when it has voxels
};

// The warnings first, in order, then each bone's flags in label order.
std::vector<SegmentationNotice> segmentationNotices(const segmentation::SegmentationResult& result);

}  // namespace osteon::studio_app
