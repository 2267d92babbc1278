#pragma once
// Stage 2, the paper's Algorithm 2: automatic seed search on cortical bone.

#include <cstdint>
#include <vector>

#include "common/Volume.h"
#include "segmentation/SegmentationParams.h"

namespace osteon::segmentation {

struct CandidateSeed {
  int64_t slice = 0;      // k
  Index3 voxel{0, 0, 0};  // (i, j, k) of the pixel that started the region
  Vec3 lps_mm{0, 0, 0};   // its centre in LPS mm
  double area_mm2 = 0;    // area of its region in the slice
  double mean_hu = 0;     // mean smoothed HU over the region
};

// Scans slice k in raster order: every pixel within params.cortical_hu (and inside
// `body`, when given) that no region covers yet becomes a seed, and its
// 8-connected region within the cortical range is grown at once, so one region
// yields one seed. Seeds whose region is smaller than params.seed_min_area_mm2 are
// dropped. When `kept_regions` is given (one slice, width × height), the pixels of
// the kept seeds' regions are set to 1 there.
std::vector<CandidateSeed> findSeedsInSlice(const CtVolume& smoothed, const Volume<uint8_t>* body, int64_t k,
                                            const SegmentationParams& params, uint8_t* kept_regions = nullptr);

}  // namespace osteon::segmentation
