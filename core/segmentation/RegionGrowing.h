#pragma once
// Stage 3, the paper's Algorithm 1: threshold-connected region growing in one slice.

#include <cstdint>
#include <vector>

#include "common/Volume.h"
#include "segmentation/SegmentationParams.h"

namespace osteon::segmentation {

// Region ids in a working volume; 0 = no region.
using RegionId = uint16_t;
using RegionVolume = Volume<RegionId>;

// One slice of the inputs, row-major (i fastest), width × height pixels.
struct SliceInputs {
  const int16_t* hu = nullptr;       // smoothed HU
  const uint8_t* allowed = nullptr;  // non-zero where growing may go; nullptr = everywhere
  int64_t width = 0, height = 0;
};

// Grows the 8-connected region of pixels p with range.contains(hu[p]), allowed[p]
// and claim[p] == 0 that contains `seed` (a pixel offset in the slice), setting
// claim[p] = id. Returns the region's pixel offsets, seed first; empty when the
// seed itself does not qualify.
std::vector<int32_t> growRegionInSlice(const SliceInputs& slice, RegionId* claim, int32_t seed, HuRange range,
                                       RegionId id);

}  // namespace osteon::segmentation
