#include "segmentation/ScanThresholds.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

namespace osteon::segmentation {
namespace {

constexpr int kLowest = -1024, kHighest = 3071;
constexpr int kSoftLow = -30, kSoftHigh = 150;  // water-like tissue; fat and air lie below
constexpr double kClearlyAbove = 5.0;           // sigmas above the soft-tissue peak

}  // namespace

std::string ScanThresholds::describe() const {
  std::ostringstream out;
  out.precision(0);
  out << std::fixed << "soft tissue " << soft_tissue_hu << " HU (spread " << soft_tissue_spread_hu << "), bright bone "
      << bright_bone_hu << " HU: bone from " << bone_lower_hu << " HU, cortical seeds from " << cortical_lower_hu
      << " HU";
  return out.str();
}

std::optional<ScanThresholds> estimateThresholds(const CtVolume& smoothed, const Volume<uint8_t>* body) {
  std::vector<int64_t> histogram(kHighest - kLowest + 1, 0);
  int64_t total = 0;
  for (size_t v = 0; v < smoothed.voxels.size(); ++v) {
    const int hu = smoothed.voxels[v];
    if (body ? body->voxels[v] == 0 : hu <= -300) continue;
    ++histogram[static_cast<size_t>(std::clamp(hu, kLowest, kHighest) - kLowest)];
    ++total;
  }
  if (total == 0) return std::nullopt;
  // The soft-tissue peak, on the histogram smoothed over ±5 HU.
  std::vector<int64_t> smoothed_counts(histogram.size(), 0);
  for (int hu = kLowest; hu <= kHighest; ++hu)
    for (int d = -5; d <= 5; ++d)
      smoothed_counts[static_cast<size_t>(hu - kLowest)] +=
          histogram[static_cast<size_t>(std::clamp(hu + d, kLowest, kHighest) - kLowest)];
  auto smoothedCount = [&](int hu) { return smoothed_counts[static_cast<size_t>(hu - kLowest)]; };
  int peak = kSoftLow;
  for (int hu = kSoftLow; hu <= kSoftHigh; ++hu)
    if (smoothedCount(hu) > smoothedCount(peak)) peak = hu;
  const int64_t peak_count = smoothedCount(peak);
  if (peak_count == 0) return std::nullopt;
  int half = peak;
  while (half < kHighest && smoothedCount(half) * 2 > peak_count) ++half;

  ScanThresholds t;
  t.soft_tissue_hu = peak;
  t.soft_tissue_spread_hu = std::max(5.0, (half - peak) / 1.1774);
  const int clearly_above = static_cast<int>(std::ceil(peak + kClearlyAbove * t.soft_tissue_spread_hu));
  int64_t above = 0;
  for (int hu = clearly_above; hu <= kHighest; ++hu) above += histogram[static_cast<size_t>(hu - kLowest)];
  if (above < total / 1000 || above == 0) return std::nullopt;
  int64_t seen = 0;
  int bright = clearly_above;
  for (int hu = clearly_above; hu <= kHighest; ++hu) {
    seen += histogram[static_cast<size_t>(hu - kLowest)];
    if (seen * 2 >= above) {
      bright = hu;
      break;
    }
  }
  t.bright_bone_hu = bright;
  t.bone_lower_hu = static_cast<int>(std::lround(0.5 * (peak + bright)));
  t.cortical_lower_hu = std::max(t.bone_lower_hu, static_cast<int>(std::lround(peak + (bright - peak) * 0.6)));
  return t;
}

}  // namespace osteon::segmentation
