#pragma once
// ITK's marker watershed over a distance map, in a translation unit of its own
// (uninstrumented in the sanitized build, as ITK's own loops are).

#include <cstdint>
#include <vector>

namespace osteon::segmentation::detail {

// The catchment basins of `depth` (x fastest, size[0] × size[1] × size[2]) seen as
// a landscape of hills: every regional maximum of `depth` inside `inside` is a
// basin's marker (ITK's RegionalMaximaImageFilter and ConnectedComponentImageFilter,
// face-connected), and ITK's MorphologicalWatershedFromMarkersImageFilter floods
// from them downhill. Returns basin ids 1..n where `inside` is non-zero, 0
// elsewhere. Throws what ITK throws.
std::vector<uint32_t> runItkDistanceWatershed(const std::vector<float>& depth, const std::vector<uint8_t>& inside,
                                              const int64_t* size);

}  // namespace osteon::segmentation::detail
