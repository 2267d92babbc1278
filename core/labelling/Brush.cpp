#include "labelling/Brush.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace osteon::labelling {

namespace {

void addDab(const VolumeGeometry& g, const BrushStroke& stroke, const Vec3& centre_lps_mm,
            std::vector<int64_t>& voxels) {
  const Vec3 centre = g.lpsToIndex(centre_lps_mm);
  Index3 lo{}, hi{};
  for (int a = 0; a < 3; ++a) {
    // The direction is a rotation, so along each index axis the ball spans ±radius / spacing.
    const double reach = stroke.radius_mm / g.spacing_mm[a];
    lo[a] = std::max<int64_t>(0, static_cast<int64_t>(std::ceil(centre[a] - reach)));
    hi[a] = std::min<int64_t>(g.size[a] - 1, static_cast<int64_t>(std::floor(centre[a] + reach)));
  }
  if (stroke.shape == BrushShape::Disc) {
    const int a = stroke.slice_axis;
    const int64_t slice = static_cast<int64_t>(std::lround(centre[a]));
    if (slice < 0 || slice >= g.size[a]) return;
    lo[a] = hi[a] = slice;
  }
  const double r2 = stroke.radius_mm * stroke.radius_mm;
  for (int64_t k = lo[2]; k <= hi[2]; ++k)
    for (int64_t j = lo[1]; j <= hi[1]; ++j)
      for (int64_t i = lo[0]; i <= hi[0]; ++i) {
        Vec3 d{(i - centre[0]) * g.spacing_mm[0], (j - centre[1]) * g.spacing_mm[1], (k - centre[2]) * g.spacing_mm[2]};
        if (stroke.shape == BrushShape::Disc) d[stroke.slice_axis] = 0;  // in the slice's plane
        if (dot(d, d) <= r2) voxels.push_back(g.offset(i, j, k));
      }
}

}  // namespace

std::vector<int64_t> voxelsUnder(const VolumeGeometry& g, const BrushStroke& stroke) {
  assert(stroke.radius_mm > 0 && stroke.slice_axis >= 0 && stroke.slice_axis < 3);
  std::vector<int64_t> voxels;
  addDab(g, stroke, stroke.centre_lps_mm, voxels);
  // Dabs a quarter of the radius apart along each segment: their union covers
  // the swept shape to within a few percent of a voxel.
  Vec3 from = stroke.centre_lps_mm;
  for (const Vec3& to : stroke.path_lps_mm) {
    const Vec3 d = to - from;
    const int steps = std::max(1, static_cast<int>(std::ceil(std::sqrt(dot(d, d)) / (stroke.radius_mm / 4))));
    for (int s = 1; s <= steps; ++s) addDab(g, stroke, from + (static_cast<double>(s) / steps) * d, voxels);
    from = to;
  }
  if (!stroke.path_lps_mm.empty()) {
    std::sort(voxels.begin(), voxels.end());
    voxels.erase(std::unique(voxels.begin(), voxels.end()), voxels.end());
  }
  return voxels;
}

}  // namespace osteon::labelling
