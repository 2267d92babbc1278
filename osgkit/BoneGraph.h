#pragma once
// Core meshes ↔ OpenSceneGraph: a scene of named, coloured bone nodes, and
// writing OSG's own formats through osgDB.

#include <filesystem>
#include <string>
#include <vector>

#include <osg/Group>
#include <osg/ref_ptr>

#include "common/Expected.h"
#include "common/TriangleMesh.h"

namespace osteon::osgkit {

// One osg::Geode per bone, named as the bone, its colour as material and vertex
// colour, with per-vertex normals; positions stay LPS mm.
osg::ref_ptr<osg::Group> makeBoneGraph(const std::vector<TriangleMesh>& meshes);

// Writes .osgb/.osgt/.osg (any osgDB writer), through a temporary file.
Status writeOsgFile(const std::vector<TriangleMesh>& meshes, const std::filesystem::path& path);

}  // namespace osteon::osgkit
