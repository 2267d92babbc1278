#include "segmentation/BodyMask.h"

#include <limits>
#include <vector>

#include "common/Parallel.h"
#include "segmentation/RegionGrowing.h"

namespace osteon::segmentation {
namespace {

void bodyInSlice(const int16_t* hu, int64_t width, int64_t height, int threshold_hu, uint8_t* body) {
  const int64_t pixels = width * height;
  std::vector<RegionId> claim(static_cast<size_t>(pixels), 0);
  const SliceInputs slice{hu, nullptr, width, height};
  const HuRange above{threshold_hu + 1, std::numeric_limits<int16_t>::max()};
  std::vector<int32_t> largest;
  for (int32_t p = 0; p < pixels; ++p) {
    if (claim[static_cast<size_t>(p)] != 0 || !above.contains(hu[p])) continue;
    std::vector<int32_t> region = growRegionInSlice(slice, claim.data(), p, above, 1);
    if (region.size() > largest.size()) largest = std::move(region);
  }
  // Everything the outside (4-connected, from the border) cannot reach is body.
  std::vector<uint8_t> in_largest(static_cast<size_t>(pixels), 0);
  for (int32_t p : largest) in_largest[static_cast<size_t>(p)] = 1;
  std::vector<uint8_t> outside(static_cast<size_t>(pixels), 0);
  std::vector<int64_t> queue;
  auto visit = [&](int64_t p) {
    if (in_largest[static_cast<size_t>(p)] || outside[static_cast<size_t>(p)]) return;
    outside[static_cast<size_t>(p)] = 1;
    queue.push_back(p);
  };
  for (int64_t x = 0; x < width; ++x) visit(x), visit((height - 1) * width + x);
  for (int64_t y = 0; y < height; ++y) visit(y * width), visit(y * width + width - 1);
  for (size_t next = 0; next < queue.size(); ++next) {
    const int64_t p = queue[next], x = p % width, y = p / width;
    if (x > 0) visit(p - 1);
    if (x + 1 < width) visit(p + 1);
    if (y > 0) visit(p - width);
    if (y + 1 < height) visit(p + width);
  }
  for (int64_t p = 0; p < pixels; ++p) body[p] = largest.empty() ? 0 : !outside[static_cast<size_t>(p)];
}

}  // namespace

Volume<uint8_t> bodyMask(const CtVolume& ct, int threshold_hu, const ProgressFn& progress) {
  const VolumeGeometry& g = ct.geometry;
  const int64_t slice_pixels = g.size[0] * g.size[1];
  Volume<uint8_t> body(g, 0);
  parallelFor(0, g.size[2], [&](int64_t k) {
    bodyInSlice(ct.voxels.data() + k * slice_pixels, g.size[0], g.size[1], threshold_hu,
                body.voxels.data() + k * slice_pixels);
  });
  report(progress, "body mask", 1.0);
  return body;
}

}  // namespace osteon::segmentation
