#pragma once
// Module-internal: ITK-backed reading and writing of single-file image formats.
// ITK types stay inside ImageFiles.cpp.

#include <filesystem>
#include <map>
#include <string>

#include "common/Expected.h"
#include "common/Volume.h"

namespace osteon::io {

using MetaData = std::map<std::string, std::string>;

enum class ImageFormat { Nrrd, Nifti, MetaImage };

// The format an extension names, or an error that lists the supported ones.
Expected<ImageFormat> imageFormatOf(const std::filesystem::path& path, bool for_writing);
const char* formatName(ImageFormat format);

struct ImageFileContents {
  VolumeGeometry geometry;
  MetaData metadata;    // the header's string key/value pairs
  int64_t clamped = 0;  // voxels whose value did not fit the pixel type
};

Expected<ImageFileContents> readImageFile(const std::filesystem::path& path, int64_t max_voxels,
                                          std::vector<int16_t>& voxels);
Expected<ImageFileContents> readImageFile(const std::filesystem::path& path, int64_t max_voxels,
                                          std::vector<uint8_t>& voxels);

Status writeImageFile(const Volume<int16_t>& volume, const MetaData& metadata, const std::filesystem::path& path);
Status writeImageFile(const Volume<uint8_t>& volume, const MetaData& metadata, const std::filesystem::path& path);

}  // namespace osteon::io
