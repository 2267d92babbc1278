#include "io/VolumeIO.h"

#include <system_error>

#include "detail/DicomSeries.h"
#include "detail/ImageFiles.h"

namespace osteon::io {

Status validate(const ReadOptions& options) {
  if (options.max_voxels < 1) return badInput("io.max_voxels: must be at least 1");
  if (!(options.slice_gap_tolerance >= 0 && options.slice_gap_tolerance <= 1))
    return badInput("io.slice_gap_tolerance: must be in [0, 1]");
  return {};
}

Expected<LoadedCt> readCtVolume(const std::filesystem::path& path, const ReadOptions& options) {
  if (Status s = validate(options); !s) return s.error();
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return badInput(path.string() + ": no such file or folder");
  if (std::filesystem::is_directory(path, ec)) return readDicomFolder(path, options);
  if (!std::filesystem::is_regular_file(path, ec)) return badInput(path.string() + ": not a regular file");
  if (std::filesystem::file_size(path, ec) == 0) return badInput(path.string() + ": file is empty");

  auto format = imageFormatOf(path, false);
  if (!format) return format.error();
  LoadedCt loaded;
  loaded.format = formatName(*format);
  report(options.progress, "reading volume", 0.0);
  auto contents = readImageFile(path, options.max_voxels, loaded.volume.voxels);
  if (!contents) return contents.error();
  loaded.volume.geometry = contents->geometry;
  if (contents->clamped > 0)
    loaded.warnings.push_back(path.string() + ": " + std::to_string(contents->clamped) +
                              " voxel values lay outside the int16 HU range and were clamped");
  report(options.progress, "reading volume", 1.0);
  return loaded;
}

Status writeCtVolume(const CtVolume& volume, const std::filesystem::path& path) {
  return writeImageFile(volume, {}, path);
}

}  // namespace osteon::io
