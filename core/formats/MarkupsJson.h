#pragma once
// Seeds as 3D Slicer Markups JSON (.mrk.json): one point list per bone, the list's
// name is the bone's name, its control points are the bone's seeds. A seed the
// user has not accepted (a candidate, a discarded one) says so in its point's
// description ("osteon:candidate", "osteon:discarded"; not selected, and a
// discarded one hidden), so 3D Slicer opens the file as it is.

#include <filesystem>
#include <string>
#include <vector>

#include "common/BoneSeeds.h"
#include "common/Expected.h"

namespace osteon::formats {

// Reads every point list; positions are converted to LPS when the file says RAS.
Expected<std::vector<BoneSeeds>> readSeeds(const std::filesystem::path& path);
// The same from text already in memory; `file` names it in errors.
Expected<std::vector<BoneSeeds>> parseSeeds(const std::string& json_text, const std::string& file);

// Writes LPS point lists, through a temporary file renamed into place.
Status writeSeeds(const std::vector<BoneSeeds>& seeds, const std::filesystem::path& path);
std::string formatSeeds(const std::vector<BoneSeeds>& seeds);

}  // namespace osteon::formats
