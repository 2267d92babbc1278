#pragma once
// Where the studio keeps its work (the labels, the seeds and the session, named
// after the CT): `--out DIR`, else beside the CT, else the user's data folder when
// the CT's folder cannot be written (common/WorkFolder.h), which the window says.

#include <filesystem>
#include <string>

#include "StudioController.h"
#include "common/Expected.h"

namespace osteon::studio_app {

struct WorkPlace {
  StudioFiles files;
  std::string notice;  // why the work is not beside the CT, and where it goes; "" when it is, or in --out
};

Expected<WorkPlace> chooseWorkPlace(const std::filesystem::path& input, const std::filesystem::path& out_dir = {});

// The studio's files for `input`, named as beside it, in `folder`.
StudioFiles studioFilesIn(const std::filesystem::path& folder, const std::filesystem::path& input);

}  // namespace osteon::studio_app
