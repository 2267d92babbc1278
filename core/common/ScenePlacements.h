#pragma once
// Bones placed by name, and measurements between points on them: what the editing
// model holds and a scene file (.scene.json, formats/PlacementsFile.h) stores.

#include <string>
#include <vector>

#include "common/Pose.h"
#include "common/Vec3.h"

namespace osteon {

struct BonePlacement {
  std::string name;
  Pose pose;
};

struct PointMeasurement {
  std::string from_bone, to_bone;
  Vec3 from_mm{0, 0, 0}, to_mm{0, 0, 0};  // on each bone as segmented
  double distance_mm = 0;                 // as placed when saved
};

struct SceneFileContents {
  std::vector<BonePlacement> bones;
  std::vector<PointMeasurement> measurements;
};

}  // namespace osteon
