#include "segmentation/BodyMask.h"

#include <algorithm>
#include <cassert>
#include <limits>
#include <vector>

#include "common/DistanceTransform.h"
#include "common/Parallel.h"
#include "segmentation/RegionGrowing.h"
#include "segmentation/SliceOutside.h"

namespace osteon::segmentation {
namespace {

void bodyInSlice(const int16_t* hu, int64_t width, int64_t height, const BodyMaskOptions& options,
                 const Vec3& spacing_mm, uint8_t* body) {
  const int64_t pixels = width * height;
  std::vector<RegionId> claim(static_cast<size_t>(pixels), 0);
  const SliceInputs slice{hu, nullptr, width, height};
  const HuRange above{options.threshold_hu + 1, std::numeric_limits<int16_t>::max()};
  std::vector<uint8_t> tissue(static_cast<size_t>(pixels));
  for (int64_t p = 0; p < pixels; ++p) tissue[static_cast<size_t>(p)] = above.contains(hu[p]);
  const std::vector<float> depth2 = squaredDistanceInSlice(tissue.data(), width, height, spacing_mm[0], spacing_mm[1]);
  // A disc of diameter t fits where the distance to the outside reaches t / 2.
  const double min_depth2 = 0.25 * options.min_thickness_mm * options.min_thickness_mm;
  const double pixel_area = spacing_mm[0] * spacing_mm[1];
  std::vector<uint8_t> kept(static_cast<size_t>(pixels), 0);
  bool any = false;
  for (int32_t p = 0; p < pixels; ++p) {
    if (claim[static_cast<size_t>(p)] != 0 || !above.contains(hu[p])) continue;
    const std::vector<int32_t> region = growRegionInSlice(slice, claim.data(), p, above, 1);
    if (static_cast<double>(region.size()) * pixel_area < options.min_area_mm2) continue;
    float deepest2 = 0;
    for (int32_t q : region) deepest2 = std::max(deepest2, depth2[static_cast<size_t>(q)]);
    if (deepest2 < min_depth2) continue;
    for (int32_t q : region) kept[static_cast<size_t>(q)] = 1;
    any = true;
  }
  // Everything the outside cannot reach is body.
  std::vector<uint8_t> outside;
  markOutside(
      width, height, [&](int64_t p) { return kept[static_cast<size_t>(p)] != 0; }, outside);
  for (int64_t p = 0; p < pixels; ++p) body[p] = any && !outside[static_cast<size_t>(p)];
}

}  // namespace

BodyMaskOptions bodyMaskOptions(const SegmentationParams& params) {
  return {params.body_threshold_hu, params.body_min_area_mm2, params.body_min_thickness_mm};
}

Volume<uint8_t> bodyMask(const CtVolume& ct, const BodyMaskOptions& options, const ProgressFn& progress) {
  assert(options.min_area_mm2 >= 0 && options.min_thickness_mm >= 0);
  const VolumeGeometry& g = ct.geometry;
  const int64_t slice_pixels = g.size[0] * g.size[1];
  Volume<uint8_t> body(g, 0);
  parallelFor(0, g.size[2], [&](int64_t k) {
    bodyInSlice(ct.voxels.data() + k * slice_pixels, g.size[0], g.size[1], options, g.spacing_mm,
                body.voxels.data() + k * slice_pixels);
  });
  report(progress, "body mask", 1.0);
  return body;
}

}  // namespace osteon::segmentation
