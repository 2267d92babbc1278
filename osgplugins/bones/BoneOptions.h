#pragma once
// The .bones pseudo-loader's options (osgDB's -O string), parsed inside the
// plugin as OSG's own plugins parse theirs.

#include <string>
#include <utility>
#include <vector>

#include "common/Expected.h"
#include "mesh/BoneMeshing.h"

namespace osteon::bonesplugin {

// Space separated:
//   smooth=taubin:20 | smooth=laplacian:10 | smooth=none
//   simplify=0.2          (keep this fraction of the triangles)
//   simplify_error=0.1    (mm)
//   labels=femur,tibia
// Errors name the option.
Expected<mesh::BoneMeshParams> parseBoneOptions(const std::string& options);

// The option string that parseBoneOptions reads back as `params`.
std::string formatBoneOptions(const mesh::BoneMeshParams& params);

// The option descriptions the plugin declares (osgconv --formats lists them).
std::vector<std::pair<std::string, std::string>> boneOptionHelp();

}  // namespace osteon::bonesplugin
