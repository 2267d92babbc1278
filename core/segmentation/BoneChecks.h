#pragma once
// What looks wrong with a bone, said with the result rather than left for the
// user to find: automatic tools are most often blamed for a wrong result that
// came without a warning.

#include <string>
#include <vector>

#include "common/LabelTable.h"

namespace osteon::segmentation {

struct BoneChecks {
  double border_area_mm2 = 0;  // of the bone on the volume's faces: it may go on outside the scan
  int64_t leak_slice = -1;     // first slice whose area jumps (see checkBones), -1 = none
  int max_hu = 0;              // brightest smoothed voxel in the bone's bounding box grown by 2 mm
  bool metal_nearby = false;   // max_hu at the top of the range (CheckLimits::metal_hu)
  struct Contact {
    uint8_t other = 0;
    double area_mm2 = 0;
  };
  std::vector<Contact> contacts;  // bones it touches, face to face, with the shared area

  // Short flags, e.g. "reaches-border", "leak-suspected-at-slice-42", "metal-nearby",
  // "wide-contact-with-tibia"; empty when nothing looks wrong.
  std::vector<std::string> flags(const LabelTable& table) const;
};

struct CheckLimits {
  double leak_area_ratio = 2.5;               // a slice with this many times the area of the one before...
  double leak_min_step_mm2 = 150;             // ...and at least this much more is a leak suspect,
  double leak_min_fraction_of_median = 0.25;  // where the smaller is this share of the bone's median slice area
  int metal_hu = 3000;                        // at the top of the scanner's range
  double wide_contact_mm2 = 400;              // bones sharing more than this surface may be one bone cut in two
  double metal_margin_mm = 2.0;
};

// Checks for every label of `labels`, indexed by label value (256 entries). The
// limits were set by looking at the phantom and the two real CTs in ../shared, so
// that they flag the 3 mm CT's vertebrae (which touch over their end plates) and
// no bone of the phantom but for reaching the border.
std::vector<BoneChecks> checkBones(const LabelImage& labels, const CtVolume& smoothed, const CheckLimits& limits = {});

}  // namespace osteon::segmentation
