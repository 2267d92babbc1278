#include "common/Volume.h"

#include <cmath>

namespace osteon {

bool VolumeGeometry::sameGrid(const VolumeGeometry& o, double tolerance_mm) const {
  if (size != o.size) return false;
  for (int a = 0; a < 3; ++a) {
    if (std::abs(spacing_mm[a] - o.spacing_mm[a]) > tolerance_mm) return false;
    if (std::abs(origin_lps_mm[a] - o.origin_lps_mm[a]) > tolerance_mm) return false;
    for (int b = 0; b < 3; ++b)
      if (std::abs(direction[a][b] - o.direction[a][b]) > 1e-6) return false;
  }
  return true;
}

Index3 nearestVoxel(const VolumeGeometry& geometry, const Vec3& lps_mm) {
  const Vec3 c = geometry.lpsToIndex(lps_mm);
  return {static_cast<int64_t>(std::lround(c[0])), static_cast<int64_t>(std::lround(c[1])),
          static_cast<int64_t>(std::lround(c[2]))};
}

IndexBox boundingBox(const VolumeGeometry& geometry, const std::vector<int64_t>& offsets) {
  IndexBox box;
  for (int64_t v : offsets) box.include(geometry.indexOf(v));
  return box;
}

}  // namespace osteon
