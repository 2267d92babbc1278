#include "segmentation/BodyMask.h"

#include <algorithm>
#include <limits>
#include <vector>

#include "common/Parallel.h"
#include "segmentation/RegionGrowing.h"
#include "segmentation/SliceOutside.h"

namespace osteon::segmentation {
namespace {

// Chamfer (3-4) distance of every above-threshold pixel to the nearest pixel that
// is not, in units of a third of a pixel; good to a few percent, which is all a
// thickness test needs.
std::vector<int32_t> insideDistance(const int16_t* hu, int64_t width, int64_t height, const HuRange& above) {
  constexpr int32_t kFar = std::numeric_limits<int32_t>::max() / 2;
  std::vector<int32_t> d(static_cast<size_t>(width * height));
  for (int64_t p = 0; p < width * height; ++p) d[static_cast<size_t>(p)] = above.contains(hu[p]) ? kFar : 0;
  auto relax = [&](int64_t x, int64_t y, int64_t dx, int64_t dy, int32_t step) {
    const int64_t nx = x + dx, ny = y + dy;
    int32_t& here = d[static_cast<size_t>(y * width + x)];
    // Outside the slice counts as outside the body.
    const int32_t there = nx < 0 || ny < 0 || nx >= width || ny >= height ? 0 : d[static_cast<size_t>(ny * width + nx)];
    here = std::min(here, there + step);
  };
  for (int64_t y = 0; y < height; ++y)
    for (int64_t x = 0; x < width; ++x) {
      if (d[static_cast<size_t>(y * width + x)] == 0) continue;
      relax(x, y, -1, 0, 3), relax(x, y, 0, -1, 3), relax(x, y, -1, -1, 4), relax(x, y, 1, -1, 4);
    }
  for (int64_t y = height - 1; y >= 0; --y)
    for (int64_t x = width - 1; x >= 0; --x) {
      if (d[static_cast<size_t>(y * width + x)] == 0) continue;
      relax(x, y, 1, 0, 3), relax(x, y, 0, 1, 3), relax(x, y, 1, 1, 4), relax(x, y, -1, 1, 4);
    }
  return d;
}

void bodyInSlice(const int16_t* hu, int64_t width, int64_t height, const BodyMaskOptions& options, double pixel_mm,
                 double pixel_area, uint8_t* body) {
  const int64_t pixels = width * height;
  std::vector<RegionId> claim(static_cast<size_t>(pixels), 0);
  const SliceInputs slice{hu, nullptr, width, height};
  const HuRange above{options.threshold_hu + 1, std::numeric_limits<int16_t>::max()};
  const std::vector<int32_t> depth = insideDistance(hu, width, height, above);
  // A disc of diameter t fits where the distance to the outside reaches t / 2.
  const double min_depth = 0.5 * options.min_thickness_mm / pixel_mm * 3.0;
  std::vector<uint8_t> kept(static_cast<size_t>(pixels), 0);
  bool any = false;
  for (int32_t p = 0; p < pixels; ++p) {
    if (claim[static_cast<size_t>(p)] != 0 || !above.contains(hu[p])) continue;
    const std::vector<int32_t> region = growRegionInSlice(slice, claim.data(), p, above, 1);
    if (static_cast<double>(region.size()) * pixel_area < options.min_area_mm2) continue;
    int32_t deepest = 0;
    for (int32_t q : region) deepest = std::max(deepest, depth[static_cast<size_t>(q)]);
    if (deepest < min_depth) continue;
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
  const VolumeGeometry& g = ct.geometry;
  const int64_t slice_pixels = g.size[0] * g.size[1];
  // Thickness in mm; a non-square pixel counts as its smaller side.
  const double pixel_mm = std::min(g.spacing_mm[0], g.spacing_mm[1]);
  const double pixel_area = g.spacing_mm[0] * g.spacing_mm[1];
  Volume<uint8_t> body(g, 0);
  parallelFor(0, g.size[2], [&](int64_t k) {
    bodyInSlice(ct.voxels.data() + k * slice_pixels, g.size[0], g.size[1], options, pixel_mm, pixel_area,
                body.voxels.data() + k * slice_pixels);
  });
  report(progress, "body mask", 1.0);
  return body;
}

}  // namespace osteon::segmentation
