#include "mesh/MeshExport.h"

namespace osteon::mesh {

Status writeMeshes(const std::vector<TriangleMesh>& meshes, const std::filesystem::path& path) {
  auto format = meshFormatOf(path);
  if (!format) return format.error();
  return (*format)->write(meshes, path);
}

}  // namespace osteon::mesh
