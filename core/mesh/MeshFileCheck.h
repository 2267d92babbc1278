#pragma once
// Checks of a mesh file's bytes before a reader trusts them. osgDB's STL, OBJ and
// PLY readers take what they can and say nothing: a truncated binary STL becomes a
// few triangles of bone, a PLY cut short a hole. Each check reads the file's own
// account of its triangles and sees that the data holds them all; the caller then
// compares that count with what the reader gave. Pure functions over bytes (the
// fuzz targets call them); nothing here allocates in proportion to a count the
// file claims before the bytes for it are there.

#include <cstdint>
#include <filesystem>
#include <string_view>

#include "common/Expected.h"
#include "common/TriangleMesh.h"
#include "mesh/MeshFormats.h"

namespace osteon::mesh {

// The file's facts, or what is wrong with it ("truncated binary STL: …"), without
// the file's name, by the check of the format named ("stl", mesh/MeshFormats.h).
// A file with no triangles is an error.
Expected<MeshFileFacts> checkMeshBytes(std::string_view bytes, std::string_view format_name);

// The same for a file on disk (by extension), errors as "FILE: problem".
Expected<MeshFileFacts> checkMeshFile(const std::filesystem::path& file);

// What a reader made of a checked file, against the file's facts: errors when
// triangles are missing; `warnings` gets one line each for a surface that is not
// closed (distances and overlaps assume closed surfaces) and for degenerate
// (zero-area) triangles. Messages start with `name`.
Status checkReadMesh(const TriangleMesh& mesh, const MeshFileFacts& facts, const std::string& name,
                     std::vector<std::string>& warnings);

}  // namespace osteon::mesh
