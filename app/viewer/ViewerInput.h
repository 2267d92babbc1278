#pragma once
// What `osteon view` shows: the bones of a label volume, read and meshed here
// (the same calls the osgdb_bones plugin makes for osgviewer), or every mesh
// file in a folder (one bone per file, read by osgDB's own STL/OBJ/PLY/.osgb
// plugins, or by Osteon's reader where osgDB has none: .glb; a bone in several
// formats is read from the one that carries its colour: .osgb, .osgt, .osg, then
// mesh/MeshFormats.h's order: .glb, .ply, .obj, .stl).

#include <filesystem>
#include <string>
#include <vector>

#include "common/Expected.h"
#include "common/TriangleMesh.h"
#include "mesh/BoneMeshing.h"

namespace osteon::viewer {

// Bones in LPS mm, each with a unique name and a colour (the file's own, else
// the label palette's). Errors name the file and the problem: a truncated or
// inconsistent mesh file (mesh/MeshFileCheck.h), a reader that gave fewer
// triangles than the file holds. `warnings` (if given) gets a line per mesh file
// whose surface is not closed or has degenerate triangles.
Expected<std::vector<TriangleMesh>> loadViewerBones(const std::filesystem::path& input,
                                                    const mesh::BoneMeshParams& params,
                                                    std::vector<std::string>* warnings = nullptr);

}  // namespace osteon::viewer
