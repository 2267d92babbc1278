#pragma once
// Seeds grouped by bone: what a Markups point list holds and what segmentation takes.

#include <optional>
#include <string>
#include <vector>

#include "common/LabelTable.h"
#include "common/Vec3.h"

namespace osteon {

// Where a seed stands in the user's validation (the paper's §3.3): only accepted
// seeds grow bones.
enum class SeedState { Candidate, Accepted, Discarded };

struct BoneSeeds {
  std::string name;                 // the bone's name, e.g. "tibia"
  std::vector<Vec3> points_lps_mm;  // seed positions in LPS millimetres
  std::optional<Rgb> color;         // display colour, when the file gives one
  std::vector<SeedState> states{};  // one per point; empty: every point is accepted
};

// The lists with their accepted points only; lists left without any are dropped.
inline std::vector<BoneSeeds> acceptedSeeds(const std::vector<BoneSeeds>& lists) {
  std::vector<BoneSeeds> accepted;
  for (const BoneSeeds& list : lists) {
    BoneSeeds kept{list.name, {}, list.color, {}};
    for (size_t p = 0; p < list.points_lps_mm.size(); ++p)
      if (list.states.empty() || list.states[p] == SeedState::Accepted)
        kept.points_lps_mm.push_back(list.points_lps_mm[p]);
    if (!kept.points_lps_mm.empty()) accepted.push_back(std::move(kept));
  }
  return accepted;
}

}  // namespace osteon
