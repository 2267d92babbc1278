#include "SeedPointing.h"

#include <algorithm>
#include <cmath>

namespace osteon::studio_app {

using formats::StudioActionKind;

formats::StudioAction toggleSeedAction(const segmentation::SessionSeed& seed, const std::string& bone) {
  const Vec3& p = seed.seed.lps_mm;
  switch (seed.state) {
    case SeedState::Candidate:
      return formats::makeAction(StudioActionKind::AcceptNear, p, kJustThisSeedMm, bone);
    case SeedState::Accepted:
      return formats::makeAction(StudioActionKind::DiscardNear, p, kJustThisSeedMm);
    case SeedState::Discarded:
      break;
  }
  return formats::makeAction(StudioActionKind::AddSeed, p, 0, bone);
}

std::optional<Vec3> pointOnNearestPlane(const Vec3& tip_lps_mm, const Vec3& crosshair_lps_mm,
                                        const VolumeGeometry& geometry, double reach_mm) {
  const Vec3 tip = geometry.lpsToIndex(tip_lps_mm), cross = geometry.lpsToIndex(crosshair_lps_mm);
  std::optional<int> nearest;
  double best_mm = reach_mm;
  for (int axis = 0; axis < 3; ++axis) {
    const double plane = std::clamp(std::round(cross[axis]), 0.0, static_cast<double>(geometry.size[axis] - 1));
    const double off_mm = std::abs(tip[axis] - plane) * geometry.spacing_mm[axis];
    if (off_mm <= best_mm) best_mm = off_mm, nearest = axis;
  }
  if (!nearest) return std::nullopt;
  Vec3 on = tip;
  on[*nearest] = std::clamp(std::round(cross[*nearest]), 0.0, static_cast<double>(geometry.size[*nearest] - 1));
  for (int axis = 0; axis < 3; ++axis)
    if (on[axis] < -0.5 || on[axis] > geometry.size[axis] - 0.5) return std::nullopt;
  return geometry.indexToLps(on);
}

std::optional<segmentation::SessionSeed> seedNearest(const segmentation::SeedSession& seeds, const Vec3& lps_mm,
                                                     double reach_mm) {
  const auto id = seeds.nearest(lps_mm, reach_mm);
  if (!id) return std::nullopt;
  auto seed = seeds.seed(*id);
  if (!seed) return std::nullopt;
  return *seed;
}

}  // namespace osteon::studio_app
