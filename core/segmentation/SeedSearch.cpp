#include "segmentation/SeedSearch.h"

#include "segmentation/RegionGrowing.h"

namespace osteon::segmentation {

std::vector<CandidateSeed> findSeedsInSlice(const CtVolume& smoothed, const Volume<uint8_t>* body, int64_t k,
                                            const SegmentationParams& params, uint8_t* kept_regions) {
  const VolumeGeometry& g = smoothed.geometry;
  const int64_t width = g.size[0], height = g.size[1], pixels = width * height;
  const SliceInputs slice{smoothed.voxels.data() + k * pixels, body ? body->voxels.data() + k * pixels : nullptr, width,
                          height};
  const double pixel_area = g.spacing_mm[0] * g.spacing_mm[1];
  std::vector<RegionId> covered(static_cast<size_t>(pixels), 0);
  std::vector<CandidateSeed> seeds;
  for (int32_t p = 0; p < pixels; ++p) {
    if (covered[static_cast<size_t>(p)] != 0 || !params.cortical_hu.contains(slice.hu[p])) continue;
    const std::vector<int32_t> region = growRegionInSlice(slice, covered.data(), p, params.cortical_hu, 1);
    if (region.empty()) continue;  // outside the body
    const double area = static_cast<double>(region.size()) * pixel_area;
    if (area < params.seed_min_area_mm2) continue;
    double sum = 0;
    for (int32_t q : region) sum += slice.hu[q];
    CandidateSeed seed;
    seed.slice = k;
    seed.voxel = {p % width, p / width, k};
    seed.lps_mm =
        g.indexToLps({static_cast<double>(seed.voxel[0]), static_cast<double>(seed.voxel[1]), static_cast<double>(k)});
    seed.area_mm2 = area;
    seed.mean_hu = sum / static_cast<double>(region.size());
    seeds.push_back(seed);
    if (kept_regions)
      for (int32_t q : region) kept_regions[q] = 1;
  }
  return seeds;
}

}  // namespace osteon::segmentation
