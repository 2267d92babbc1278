#include "mesh/MeshFileCheck.h"

#include <string>
#include <vector>

#include "common/Text.h"
#include "common/TextFile.h"
#include "common/Vec3.h"
#include "mesh/MeshMetrics.h"

namespace osteon::mesh {

Expected<MeshFileFacts> checkMeshBytes(std::string_view bytes, std::string_view format_name) {
  const MeshFileFormat* format = meshFormatNamed(format_name);
  if (!format) return badInput("unknown mesh format '" + std::string(format_name) + "'");
  return format->check(bytes);
}

Expected<MeshFileFacts> checkMeshFile(const std::filesystem::path& file) {
  auto format = meshFormatOf(file);
  if (!format) return format.error();
  auto bytes = readTextFile(file);
  if (!bytes) return bytes.error();
  auto facts = (*format)->check(*bytes);
  if (!facts) return badInput(file.string() + ": " + facts.error().message);
  return facts;
}

Status checkReadMesh(const TriangleMesh& mesh, const MeshFileFacts& facts, const std::string& name,
                     std::vector<std::string>& warnings) {
  if (mesh.triangleCount() < facts.triangles)
    return badInput(name + ": the reader gave " + withThousands(static_cast<long long>(mesh.triangleCount())) +
                    " of the " + withThousands(static_cast<long long>(facts.triangles)) + " triangles the file holds");
  size_t degenerate = 0;
  for (size_t t = 0; t < mesh.triangleCount(); ++t) {
    const Point3f& a = mesh.positions[mesh.indices[3 * t]];
    const Point3f& b = mesh.positions[mesh.indices[3 * t + 1]];
    const Point3f& c = mesh.positions[mesh.indices[3 * t + 2]];
    const Vec3 u{b[0] - a[0], b[1] - a[1], b[2] - a[2]}, v{c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    degenerate += norm(cross(u, v)) <= 1e-12;
  }
  if (degenerate)
    warnings.push_back(name + ": " + withThousands(static_cast<long long>(degenerate)) +
                       " degenerate (zero-area) triangles");
  const MeshMetrics m = measure(mesh);
  if (!m.watertight())
    warnings.push_back(name + ": the surface is not closed (" + withThousands(m.boundary_edges) + " open edges, " +
                       withThousands(m.non_manifold_edges) + " non-manifold, " + withThousands(m.misoriented_edges) +
                       " misoriented): distances and overlaps assume closed surfaces");
  return {};
}

}  // namespace osteon::mesh
