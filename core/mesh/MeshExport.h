#pragma once
// Mesh files, in any format of mesh/MeshFormats.h, chosen by the extension. OSG's
// own formats are written by osgplugins/ through osgDB.

#include <filesystem>
#include <vector>

#include "common/Expected.h"
#include "common/TriangleMesh.h"
#include "mesh/MeshFormats.h"

namespace osteon::mesh {

// Writes one file holding all the meshes (STL: one solid; OBJ: one named object and
// material each; PLY: one vertex list with each mesh's colour; glTF: one node and
// material each). Written to a temporary file, renamed when complete.
Status writeMeshes(const std::vector<TriangleMesh>& meshes, const std::filesystem::path& path);

}  // namespace osteon::mesh
