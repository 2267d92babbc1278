#pragma once
// A seed inside a bone starts growth from the points where rays meet its cortex
// (SeedPlacement.h). Where that cortex is thin and reads below the threshold, a
// ray passes through it and meets the next bone instead: from the patella's
// middle, through its posterior shell, onto the femur's trochlea; the femur's
// surface is then seeded as patella, and the split gives the patella part of it.
// Such hits are told apart by where they lead. Each bone-range region seeds reach
// (the growth connectivity, in 3D) is counted: a placement's hits in a region
// where another bone holds as many seeds as its own bone or more are dropped, as
// long as the placement keeps hits in a region its own bone holds most of. Bones
// that touch at the threshold (one region for both) keep every hit.

#include <cstdint>
#include <vector>

#include "segmentation/SeedPlacement.h"

namespace osteon::segmentation {

// `placements[b]` are bone b's placed seeds; only InsideCortex ones lose voxels.
// Returns, per bone, the ray hits dropped.
std::vector<int64_t> dropEscapedRayHits(const GrowthDomain& domain, std::vector<std::vector<PlacedSeed>>& placements);

}  // namespace osteon::segmentation
