#pragma once
// Seeds grouped by bone: what a Markups point list holds and what segmentation takes.

#include <optional>
#include <string>
#include <vector>

#include "common/LabelTable.h"
#include "common/Vec3.h"

namespace osteon {

struct BoneSeeds {
  std::string name;                  // the bone's name, e.g. "tibia"
  std::vector<Vec3> points_lps_mm;   // seed positions in LPS millimetres
  std::optional<Rgb> color;          // display colour, when the file gives one
};

}  // namespace osteon
