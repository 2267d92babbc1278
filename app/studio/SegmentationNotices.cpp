#include "SegmentationNotices.h"

namespace osteon::studio_app {
namespace {

// The NAME of the first "bone 'NAME'" in a warning; "" when it names none.
std::string boneNamedIn(const std::string& warning) {
  const std::string mark = "bone '";
  const size_t start = warning.find(mark);
  if (start == std::string::npos) return "";
  const size_t end = warning.find('\'', start + mark.size());
  return end == std::string::npos ? "" : warning.substr(start + mark.size(), end - start - mark.size());
}

std::optional<Vec3> centreOf(const segmentation::SegmentationResult& result, const std::string& bone) {
  for (const segmentation::BoneSummary& b : result.bones)
    if (b.name == bone && b.voxels > 0) return 0.5 * (b.min_lps_mm + b.max_lps_mm);
  return std::nullopt;
}

}  // namespace

std::vector<SegmentationNotice> segmentationNotices(const segmentation::SegmentationResult& result) {
  std::vector<SegmentationNotice> notices;
  for (const std::string& warning : result.warnings) {
    const std::string bone = boneNamedIn(warning);
    notices.push_back({warning, bone, bone.empty() ? std::nullopt : centreOf(result, bone)});
  }
  for (const segmentation::BoneSummary& b : result.bones)
    for (const std::string& flag : b.flags) notices.push_back({b.name + ": " + flag, b.name, centreOf(result, b.name)});
  return notices;
}

}  // namespace osteon::studio_app
