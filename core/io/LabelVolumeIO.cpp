#include "io/LabelVolumeIO.h"

#include <algorithm>
#include <system_error>

#include "common/Text.h"
#include "common/TextFile.h"
#include "detail/ImageFiles.h"
#include "detail/SlicerSegmentation.h"

namespace osteon::io {
namespace {

// Values present in the image but missing from the table get a generic entry.
void completeTable(const LabelImage& image, LabelTable& table) {
  const std::vector<int64_t> counts = countLabels(image);
  for (int v = 1; v < 256; ++v) {
    if (counts[v] == 0 || table.findByValue(static_cast<uint8_t>(v))) continue;
    table.labels.push_back(
        {static_cast<uint8_t>(v), "label-" + std::to_string(v), defaultLabelColor(static_cast<size_t>(v - 1))});
  }
  std::sort(table.labels.begin(), table.labels.end(),
            [](const LabelInfo& a, const LabelInfo& b) { return a.value < b.value; });
}

bool isNifti(const std::filesystem::path& path) {
  auto format = imageFormatOf(path, false);
  return format && *format == ImageFormat::Nifti;
}

}  // namespace

std::filesystem::path colorTablePathFor(const std::filesystem::path& nifti_path) {
  const std::string name = nifti_path.filename().string();
  const std::string ext = compoundExtension(nifti_path);
  return nifti_path.parent_path() / (name.substr(0, name.size() - ext.size()) + ".ctbl");
}

Expected<LabelledVolume> readLabelVolume(const std::filesystem::path& path, int64_t max_voxels) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return badInput(path.string() + ": no such file");
  if (std::filesystem::file_size(path, ec) == 0) return badInput(path.string() + ": file is empty");
  LabelledVolume labels;
  auto contents = readImageFile(path, max_voxels, labels.image.voxels);
  if (!contents) return contents.error();
  if (contents->clamped > 0)
    return badInput(path.string() + ": " + std::to_string(contents->clamped) +
                    " voxels hold values outside 0–255; not a label volume");
  labels.image.geometry = contents->geometry;

  if (isNifti(path)) {
    const std::filesystem::path table_path = colorTablePathFor(path);
    if (std::filesystem::exists(table_path, ec)) {
      auto text = readTextFile(table_path);
      if (!text) return text.error();
      auto table = parseColorTable(*text, table_path.string());
      if (!table) return table.error();
      labels.table = std::move(*table);
    }
  } else {
    auto table = labelTableFromMetaData(contents->metadata, path.string());
    if (!table) return table.error();
    labels.table = std::move(*table);
  }
  completeTable(labels.image, labels.table);
  return labels;
}

Status checkLabelOutputPath(const std::filesystem::path& path) {
  auto format = imageFormatOf(path, true);
  if (!format) return format.error();
  if (*format == ImageFormat::MetaImage)
    return badInput(path.string() + ": label volumes are written as .seg.nrrd or .nii.gz");
  return {};
}

Status writeLabelVolume(const LabelledVolume& labels, const std::filesystem::path& path) {
  if (Status s = checkLabelOutputPath(path); !s) return s;
  auto format = imageFormatOf(path, true);
  if (*format == ImageFormat::Nifti) {
    if (Status s = writeImageFile(labels.image, {}, path); !s) return s;
    return writeTextFile(formatColorTable(labels.table), colorTablePathFor(path));
  }
  return writeImageFile(labels.image, segmentationMetaData(labels), path);
}

}  // namespace osteon::io
