#pragma once
// Reading volumes for subcommands: warnings shown, progress drawn, summaries formatted.

#include <filesystem>
#include <string>

#include "Command.h"
#include "common/LabelTable.h"
#include "io/VolumeIO.h"

namespace osteon::app {

Expected<io::LoadedCt> loadCt(RunContext& context, const std::filesystem::path& path);
Expected<LabelledVolume> loadLabels(RunContext& context, const std::filesystem::path& path);

// Whether a path names a label volume rather than a CT (.seg.nrrd, or a NIfTI
// with a colour table beside it).
bool looksLikeLabelFile(const std::filesystem::path& path);

std::string describeGeometry(const VolumeGeometry& geometry);
// One line per label: value, name, voxels, mL.
std::string describeLabels(const LabelledVolume& labels);
// "path (size)" for the summary of written files.
std::string describeWrittenFile(const std::filesystem::path& path);

}  // namespace osteon::app
