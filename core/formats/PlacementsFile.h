#pragma once
// Bone placements as an Osteon scene file (.scene.json): the pose of each bone by
// name, so a reduction can be saved, shared and replayed (the viewer's save and
// load, and its --scene option).
//
//   {"osteon_scene": 1, "frame": "LPS", "units": "mm",
//    "bones": [{"name": "femur",
//               "rotation": [[1,0,0],[0,1,0],[0,0,1]],   // row-major, proper rotation
//               "translation_mm": [0, 0, -2.5]}]}
//
// world = rotation · p + translation, p the bone's point as segmented (LPS mm).

#include <filesystem>
#include <string>
#include <vector>

#include "common/Expected.h"
#include "common/Pose.h"

namespace osteon::formats {

struct BonePlacement {
  std::string name;
  Pose pose;
};

// Errors name the file and the bone; a rotation must be orthonormal with
// determinant +1 to within 1e-6.
Expected<std::vector<BonePlacement>> readPlacements(const std::filesystem::path& path);
Expected<std::vector<BonePlacement>> parsePlacements(const std::string& json_text, const std::string& file);

// Through a temporary file renamed into place.
Status writePlacements(const std::vector<BonePlacement>& bones, const std::filesystem::path& path);
std::string formatPlacements(const std::vector<BonePlacement>& bones);

}  // namespace osteon::formats
