#pragma once
// Exact Euclidean distance transform (Felzenszwalb & Huttenlocher's lower envelope
// of parabolas, one axis at a time), in millimetres on anisotropic grids.

#include <cstdint>
#include <vector>

#include "common/Volume.h"

namespace osteon {

// For every voxel where `inside` is non-zero, the squared distance in mm² from its
// centre to the nearest voxel centre where it is zero; 0 elsewhere. Beyond the
// volume's border counts as inside (a shape cut by the border is not thinned there).
std::vector<float> squaredDistanceToOutside(const Volume<uint8_t>& inside);

// For each voxel of `region` (linear offsets into `geometry`), its squared
// distance in mm² to the nearest voxel centre outside the region, computed on
// the region's box with a border of outside (so the volume's edge does not count
// as inside); in the order of `region`.
std::vector<float> squaredDepthInRegion(const VolumeGeometry& geometry, const std::vector<int64_t>& region);

// The same in one slice (width × height, row-major), on the calling thread; here
// beyond the slice's border counts as outside (a region cut by it is thin there).
std::vector<float> squaredDistanceInSlice(const uint8_t* inside, int64_t width, int64_t height, double spacing_x,
                                          double spacing_y);

}  // namespace osteon
