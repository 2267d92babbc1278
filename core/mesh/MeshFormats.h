#pragma once
// The mesh file formats Osteon writes, checks and (where osgDB has no reader)
// reads: one row each in MeshFormats.cpp. A new format is its file under detail/
// (writer, checker, reader), its row, its line in CMakeLists.txt and a seed in
// fuzz/seeds/mesh_NAME/, from which the fuzz build makes its target. OSG's own
// formats (.osgb, .osgt) are written by osgkit through osgDB.

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "common/Expected.h"
#include "common/TriangleMesh.h"

namespace osteon::mesh {

struct MeshFileFacts {
  uint64_t triangles = 0;  // polygons split into fans: n − 2 triangles each
  uint64_t vertices = 0;   // as the file lists them (STL: three per triangle)
};

struct MeshFileFormat {
  const char* name;         // "stl": the extension without its dot, and `osteon mesh --format`'s word
  const char* description;  // for help texts
  // Writes one file holding all the meshes, to a temporary file renamed when complete.
  Status (*write)(const std::vector<TriangleMesh>& meshes, const std::filesystem::path& path);
  // The file's own account of its triangles, or what is wrong with it (without the file's name);
  // never allocates in proportion to a count the file claims before the bytes for it are there.
  Expected<MeshFileFacts> (*check)(std::string_view bytes);
  // Osteon's reader, for a format osgDB cannot read; nullptr where osgDB's plugin reads it.
  // One mesh per mesh in the file, with its name and colour (metadata that is missing: empty, grey).
  Expected<std::vector<TriangleMesh>> (*read)(std::string_view bytes);
};

// Every format, in the order the viewer prefers when one bone is in several:
// those that carry the bone's colour first.
const std::vector<MeshFileFormat>& meshFileFormats();

// By name ("stl"); nullptr for an unknown name.
const MeshFileFormat* meshFormatNamed(std::string_view name);

// By extension (case-insensitive); errors name the path and the formats known.
Expected<const MeshFileFormat*> meshFormatOf(const std::filesystem::path& path);

// ".glb, .ply, .obj, .stl", for messages.
std::string meshExtensionList();

}  // namespace osteon::mesh
