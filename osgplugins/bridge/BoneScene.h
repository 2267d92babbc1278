#pragma once
// Core meshes ↔ OpenSceneGraph: a scene of named, coloured bone nodes, the
// plugin's option string, and writing OSG's own formats through osgDB.

#include <filesystem>
#include <string>
#include <vector>

#include <osg/Group>
#include <osg/ref_ptr>

#include "common/Expected.h"
#include "common/TriangleMesh.h"
#include "mesh/BoneMeshing.h"

namespace osteon::osgbridge {

// One osg::Geode per bone, named as the bone, its colour as material and vertex
// colour, with per-vertex normals; positions stay LPS mm.
osg::ref_ptr<osg::Group> makeBoneScene(const std::vector<TriangleMesh>& meshes);

// Parses the pseudo-loader's options, space separated:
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

// Writes .osgb/.osgt/.osg (any osgDB writer), through a temporary file.
Status writeOsgScene(const std::vector<TriangleMesh>& meshes, const std::filesystem::path& path);

}  // namespace osteon::osgbridge
