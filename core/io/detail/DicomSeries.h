#pragma once
// Module-internal: DICOM folder scanning, series validation and slice reading.

#include <filesystem>

#include "io/VolumeIO.h"

namespace osteon::io {

Expected<LoadedCt> readDicomFolder(const std::filesystem::path& folder, const ReadOptions& options);

}  // namespace osteon::io
