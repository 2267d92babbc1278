#pragma once
// Bones that touch through a thin contact: a joint space bridged by partial
// volume, an osteophyte, a facet joint. Filled, each bone is thick and the contact
// is thin, so the parts of the group deeper than a few millimetres inside it fall
// apart into one core per bone (a distance-transform split, as used for touching
// cells and grains).

#include <cstdint>
#include <vector>

#include "common/Volume.h"

namespace osteon::segmentation {

// `group`: the voxel offsets of one connected group. The holes of its slices
// across each of the three axes are filled (a bone's interior is bone), then the voxels more than depth_mm from outside
// it form cores; cores of at least min_core_voxels reach out through the filled shape as far as its surface, and the
// group's voxels each reaches are returned as that core's markers for competitive growth. Fewer than two cores: the
// group is one bone, and nothing is returned.
std::vector<std::vector<int64_t>> coresBeyondThinContacts(const VolumeGeometry& g, const std::vector<int64_t>& group,
                                                          double depth_mm, double min_core_voxels);

}  // namespace osteon::segmentation
