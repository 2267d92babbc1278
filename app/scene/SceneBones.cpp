#include "SceneBones.h"

#include <cmath>

#include "ViewerInput.h"
#include "common/Text.h"
#include "phantom/KneePhantom.h"

namespace osteon::scene_app {
namespace {

Expected<std::vector<TriangleMesh>> phantomBones(const formats::SceneBonesSource& source,
                                                 const mesh::BoneMeshParams& params, SceneBones& bones) {
  phantom::PhantomParams p;
  for (int axis = 0; axis < 3; ++axis)
    p.size[axis] = static_cast<int64_t>(std::ceil(p.field_of_view_mm[axis] / source.voxel_mm));
  p.spacing_mm = {source.voxel_mm, source.voxel_mm, source.voxel_mm};
  p.fracture = source.fracture;
  p.fracture_displaced = false;  // meshed where they broke off: touching meshes that never cross at rest
  auto knee = phantom::makeKneePhantom(p);
  if (!knee) return knee.error();
  auto meshes = mesh::meshBones(knee->truth, params);
  if (!meshes) return meshes.error();
  if (source.fracture) {
    std::vector<formats::BonePlacement> injury, truth;
    for (const phantom::FragmentReduction& f : knee->injuries) {
      injury.push_back({f.name, f.pose});
      truth.push_back({f.name, Pose{}});
    }
    bones.placements[kInjuryPlacement] = injury;
    bones.placements[kTruthPlacement] = truth;
  }
  return std::move(meshes->meshes);
}

}  // namespace

std::vector<std::string> SceneBones::names() const {
  std::vector<std::string> names;
  for (const TriangleMesh& m : meshes) names.push_back(m.name);
  return names;
}

std::vector<std::string> SceneBones::placementNames() const {
  std::vector<std::string> names;
  for (const auto& [name, placement] : placements) names.push_back(name);
  return names;
}

Expected<SceneBones> loadSceneBones(const formats::SceneScript& script, const mesh::BoneMeshParams& params,
                                    const std::function<void(const std::string&)>& info) {
  SceneBones bones;
  const formats::SceneBonesSource& source = script.bones;
  std::vector<std::string> warnings;
  Expected<std::vector<TriangleMesh>> meshes = source.kind == formats::SceneBonesSource::Kind::Phantom
                                                   ? phantomBones(source, params, bones)
                                                   : viewer::loadViewerBones(source.path, params, &warnings);
  if (!meshes) return badInput(script.file.string() + ": bones: " + meshes.error().message);
  for (const std::string& w : warnings) info("warning: " + w);
  bones.meshes = std::move(*meshes);
  bones.placements[kSegmentedPlacement] = {};
  for (const auto& [name, file] : script.placements) {
    auto placement = formats::readPlacements(file);
    if (!placement) return badInput(script.file.string() + ": placements." + name + ": " + placement.error().message);
    for (const formats::BonePlacement& p : *placement) {
      bool known = false;
      for (const TriangleMesh& m : bones.meshes) known = known || m.name == p.name;
      if (!known) return badInput(file.string() + ": bone '" + p.name + "' is not in this scene");
    }
    bones.placements[name] = *placement;
  }
  return bones;
}

}  // namespace osteon::scene_app
