#pragma once
// The bones a scene script names, loaded: a label volume meshed as `osteon mesh`
// does, a folder of meshes, or the built-in phantom's truth labels meshed; and the
// placements its steps may use by name.

#include <functional>
#include <string>
#include <vector>

#include "common/Expected.h"
#include "common/TriangleMesh.h"
#include "formats/SceneScript.h"
#include "mesh/BoneMeshing.h"
#include "scene/SceneRun.h"

namespace osteon::scene_app {

// Always there: every bone as segmented.
inline constexpr const char* kSegmentedPlacement = "segmented";
// A fractured phantom's: each fragment where the injury moved it ("injury"), and
// where it broke off ("truth", which is as segmented: the fragments are meshed there).
inline constexpr const char* kInjuryPlacement = "injury";
inline constexpr const char* kTruthPlacement = "truth";

struct SceneBones {
  std::vector<TriangleMesh> meshes;
  scene::PlacementSets placements;
  std::vector<std::string> names() const;
  std::vector<std::string> placementNames() const;
};

// Errors name the file (the script's, a label volume, a mesh, a placements file).
Expected<SceneBones> loadSceneBones(const formats::SceneScript& script, const mesh::BoneMeshParams& params,
                                    const std::function<void(const std::string&)>& info);

}  // namespace osteon::scene_app
