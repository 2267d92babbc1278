#include "VolumeLoading.h"

#include <cstdio>
#include <sstream>
#include <system_error>

#include "common/Text.h"
#include "io/LabelVolumeIO.h"

namespace osteon::app {

Expected<io::LoadedCt> loadCt(RunContext& context, const std::filesystem::path& path) {
  io::ReadOptions options = context.params.read;
  options.progress = context.console.progressBar();
  auto loaded = io::readCtVolume(path, options);
  context.console.endProgress();
  if (loaded)
    for (const std::string& w : loaded->warnings) context.console.warning(w);
  return loaded;
}

Expected<LabelledVolume> loadLabels(RunContext& context, const std::filesystem::path& path) {
  return io::readLabelVolume(path, context.params.read.max_voxels);
}

bool looksLikeLabelFile(const std::filesystem::path& path) {
  std::error_code ec;
  const std::string name = toLower(path.filename().string());
  if (endsWith(name, ".seg.nrrd")) return true;
  return (endsWith(name, ".nii") || endsWith(name, ".nii.gz")) &&
         std::filesystem::exists(io::colorTablePathFor(path), ec);
}

std::string describeGeometry(const VolumeGeometry& g) {
  char line[512];
  std::snprintf(line, sizeof line,
                "size %lld x %lld x %lld voxels, spacing %.4g x %.4g x %.4g mm, origin (%.2f, %.2f, %.2f) mm LPS\n"
                "direction [%.3f %.3f %.3f; %.3f %.3f %.3f; %.3f %.3f %.3f]",
                static_cast<long long>(g.size[0]), static_cast<long long>(g.size[1]), static_cast<long long>(g.size[2]),
                g.spacing_mm[0], g.spacing_mm[1], g.spacing_mm[2], g.origin_lps_mm[0], g.origin_lps_mm[1],
                g.origin_lps_mm[2], g.direction[0][0], g.direction[0][1], g.direction[0][2], g.direction[1][0],
                g.direction[1][1], g.direction[1][2], g.direction[2][0], g.direction[2][1], g.direction[2][2]);
  return line;
}

std::string describeLabels(const LabelledVolume& labels) {
  const std::vector<int64_t> counts = countLabels(labels.image);
  const double voxel_ml = labels.image.geometry.voxelVolumeMm3() / 1000.0;
  std::string out;
  for (const LabelInfo& l : labels.table.labels) {
    char line[256];
    std::snprintf(line, sizeof line, "  %3d %-16s %10lld voxels %9.2f mL", int(l.value), l.name.c_str(),
                  static_cast<long long>(counts[l.value]), counts[l.value] * voxel_ml);
    out += std::string(line) + "\n";
  }
  return out;
}

std::string describeWrittenFile(const std::filesystem::path& path) {
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  return path.string() + " (" + (ec ? std::string("?") : formatBytes(size)) + ")";
}

}  // namespace osteon::app
