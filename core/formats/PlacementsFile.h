#pragma once
// Bone placements as an Osteon scene file (.scene.json): the pose of each bone by
// name, so a reduction can be saved, shared and replayed (the viewer's save and
// load, and its --scene option).
//
//   {"osteon_scene": 1, "frame": "LPS", "units": "mm",
//    "bones": [{"name": "femur",
//               "rotation": [[1,0,0],[0,1,0],[0,0,1]],   // row-major, proper rotation
//               "translation_mm": [0, 0, -2.5]}],
//    "measurements": [{"from": {"bone": "femur", "at_mm": [1, 2, 3]},      // optional
//                      "to": {"bone": "tibia", "at_mm": [4, 5, 6]}, "distance_mm": 12.3}]}
//
// world = rotation · p + translation, p the bone's point as segmented (LPS mm).
// A measurement's points are on its bones as segmented, so it follows them;
// distance_mm is what it measured when saved (for the reader; loading recomputes it).

#include <filesystem>
#include <string>
#include <vector>

#include "common/Expected.h"
#include "common/ScenePlacements.h"

namespace osteon::formats {

using osteon::BonePlacement;
using osteon::PointMeasurement;
using osteon::SceneFileContents;
Expected<SceneFileContents> readSceneFile(const std::filesystem::path& path);
Expected<SceneFileContents> parseSceneFile(const std::string& json_text, const std::string& file);
Status writeSceneFile(const SceneFileContents& contents, const std::filesystem::path& path);
std::string formatSceneFile(const SceneFileContents& contents);

// Errors name the file and the bone; a rotation must be orthonormal with
// determinant +1 to within 1e-6.
Expected<std::vector<BonePlacement>> readPlacements(const std::filesystem::path& path);
Expected<std::vector<BonePlacement>> parsePlacements(const std::string& json_text, const std::string& file);

// Through a temporary file renamed into place.
Status writePlacements(const std::vector<BonePlacement>& bones, const std::filesystem::path& path);
std::string formatPlacements(const std::vector<BonePlacement>& bones);

}  // namespace osteon::formats
