#pragma once
// Module-internal: checks that a NIfTI file (.nii or .nii.gz) holds all the voxel
// data its header promises and, when compressed, that the gzip stream is whole.
// ITK's NIfTI reader accepts a truncated file without complaint and hands back a
// volume whose tail is garbage; this check runs first.

#include <filesystem>

#include "common/Expected.h"

namespace osteon::io {

Status checkNiftiFile(const std::filesystem::path& path);

}  // namespace osteon::io
