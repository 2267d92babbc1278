#pragma once
// Module-internal: checks that an image file holds all the voxel data its header
// promises, before ITK reads it. ITK's NIfTI and MetaImage readers accept a
// truncated file without complaint and hand back a volume whose tail is garbage.

#include <filesystem>

#include "common/Expected.h"

namespace osteon::io {

// .nii or .nii.gz: enough bytes after the header, and, when compressed, a whole
// gzip stream with correct CRCs.
Status checkNiftiFile(const std::filesystem::path& path);

// .mha or .mhd: the data (local, or the file ElementDataFile names) has as many
// bytes as DimSize × ElementType, inflating it when CompressedData is true.
Status checkMetaImageFile(const std::filesystem::path& path);

}  // namespace osteon::io
