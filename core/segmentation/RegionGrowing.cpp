#include "segmentation/RegionGrowing.h"

namespace osteon::segmentation {

std::vector<int32_t> growRegionInSlice(const SliceInputs& s, RegionId* claim, int32_t seed, HuRange range,
                                       RegionId id) {
  auto qualifies = [&](int64_t p) {
    return claim[p] == 0 && range.contains(s.hu[p]) && (s.allowed == nullptr || s.allowed[p] != 0);
  };
  std::vector<int32_t> region;
  if (seed < 0 || seed >= s.width * s.height || !qualifies(seed)) return region;
  claim[seed] = id;
  region.push_back(seed);
  // The region list doubles as the queue: pixels are appended once, when claimed.
  for (size_t next = 0; next < region.size(); ++next) {
    const int64_t p = region[next];
    const int64_t x = p % s.width, y = p / s.width;
    for (int64_t dy = -1; dy <= 1; ++dy) {
      const int64_t ny = y + dy;
      if (ny < 0 || ny >= s.height) continue;
      for (int64_t dx = -1; dx <= 1; ++dx) {
        const int64_t nx = x + dx;
        if ((dx == 0 && dy == 0) || nx < 0 || nx >= s.width) continue;
        const int64_t q = ny * s.width + nx;
        if (!qualifies(q)) continue;
        claim[q] = id;
        region.push_back(static_cast<int32_t>(q));
      }
    }
  }
  return region;
}

}  // namespace osteon::segmentation
