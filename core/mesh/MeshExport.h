#pragma once
// Mesh files: binary STL, OBJ (with a .mtl for colours) and binary PLY (with
// per-vertex colours). OSG's own formats are written by osgplugins/ through osgDB.

#include <filesystem>
#include <vector>

#include "common/Expected.h"
#include "common/TriangleMesh.h"

namespace osteon::mesh {

enum class MeshFormat { Stl, Obj, Ply };

// By extension: .stl, .obj, .ply (case-insensitive); errors name the path.
Expected<MeshFormat> meshFormatOf(const std::filesystem::path& path);

// Writes one file holding all the meshes (one STL solid per file holds them all,
// concatenated; OBJ keeps one named object and material each; PLY one vertex list
// with each mesh's colour). Written to a temporary file, renamed when complete.
Status writeMeshes(const std::vector<TriangleMesh>& meshes, const std::filesystem::path& path);

}  // namespace osteon::mesh
