#pragma once
// What pointing at seeds does, whether with the mouse on a slice view or with the
// tracked stylus in the stereo view: a seed pointed at changes state (a candidate
// is accepted into the current bone, an accepted seed discarded, a discarded one
// placed again in the current bone), and the stylus places a new seed where its
// tip touches one of the three slice planes. OSG-free.

#include <optional>
#include <string>

#include "common/Volume.h"
#include "formats/StudioScript.h"
#include "segmentation/SeedSession.h"

namespace osteon::studio_app {

// How near the stylus's tip must be: to a slice plane for a seed to be placed on
// it, to a seed for it to change state. A tracked tip shakes by a few mm in the
// hand; within a slab this thick it still counts as on the plane.
inline constexpr double kStylusPlaneReachMm = 10;
inline constexpr double kStylusSeedReachMm = 8;

// An action at a seed's own position with this radius takes that seed only.
inline constexpr double kJustThisSeedMm = 1e-3;

// The action that changes `seed`'s state, as a click on it does.
formats::StudioAction toggleSeedAction(const segmentation::SessionSeed& seed, const std::string& bone);

// Where the tip touches the nearest of the three slice planes through the voxel
// nearest `crosshair_lps_mm` (the planes the views show): the tip projected onto
// that plane, when it is within reach_mm of it and the projection lies inside
// the volume; none otherwise.
std::optional<Vec3> pointOnNearestPlane(const Vec3& tip_lps_mm, const Vec3& crosshair_lps_mm,
                                        const VolumeGeometry& geometry, double reach_mm = kStylusPlaneReachMm);

// The seed nearest the point within reach_mm, any state.
std::optional<segmentation::SessionSeed> seedNearest(const segmentation::SeedSession& seeds, const Vec3& lps_mm,
                                                     double reach_mm = kStylusSeedReachMm);

}  // namespace osteon::studio_app
