#include "mesh/KeepVolume.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "common/Vec3.h"
#include "mesh/MeshMetrics.h"

namespace osteon::mesh {
namespace {

Vec3 vertexAt(const TriangleMesh& mesh, uint32_t v) {
  const Point3f& p = mesh.positions[v];
  return {p[0], p[1], p[2]};
}

}  // namespace

VolumeRestoration keepVolume(TriangleMesh& mesh, double target_ml, double max_step_mm, const MayMove& may_move) {
  VolumeRestoration r;
  r.volume_before_ml = r.volume_after_ml = enclosedVolumeMl(mesh);
  if (!(target_ml > 0) || !(r.volume_before_ml > 0) || !edgeTopology(mesh.indices).watertight()) return r;
  const double target_mm3 = 1000 * target_ml;
  const size_t count = mesh.positions.size();
  std::vector<Vec3> normal(count);
  std::vector<double> area(count);  // a third of the triangles' around each vertex
  std::vector<uint8_t> moves(count);
  constexpr int kRounds = 4;  // the offset changes the area a little: each round closes most of what is left
  double volume_ml = r.volume_before_ml;
  for (int round = 0; round < kRounds; ++round) {
    const double missing_mm3 = target_mm3 - 1000 * volume_ml;
    if (std::abs(missing_mm3) <= 1e-4 * target_mm3) break;
    std::fill(normal.begin(), normal.end(), Vec3{0, 0, 0});
    std::fill(area.begin(), area.end(), 0.0);
    double total_area = 0;
    for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
      const uint32_t a = mesh.indices[t], b = mesh.indices[t + 1], c = mesh.indices[t + 2];
      const Vec3 twice = cross(vertexAt(mesh, b) - vertexAt(mesh, a), vertexAt(mesh, c) - vertexAt(mesh, a));
      const double third = norm(twice) / 6;
      for (uint32_t v : {a, b, c}) normal[v] = normal[v] + twice, area[v] += third;
      total_area += 3 * third;
    }
    if (!(total_area > 0)) break;
    const double step = std::clamp(missing_mm3 / total_area, -max_step_mm, max_step_mm);
    double moving_area = 0;
    r.vertices_held = 0;
    for (size_t v = 0; v < count; ++v) {
      moves[v] = area[v] > 0 && norm(normal[v]) > 0 && may_move(mesh.positions[v], step);
      if (moves[v])
        moving_area += area[v];
      else
        r.vertices_held += area[v] > 0;
    }
    if (!(moving_area > 0)) break;
    const double offset = std::clamp(missing_mm3 / moving_area, -max_step_mm, max_step_mm);
    for (size_t v = 0; v < count; ++v) {
      if (!moves[v]) continue;
      const Vec3 n = (offset / norm(normal[v])) * normal[v];
      for (int a = 0; a < 3; ++a)
        mesh.positions[v][static_cast<size_t>(a)] += static_cast<float>(n[static_cast<size_t>(a)]);
    }
    r.offset_mm += offset;
    volume_ml = enclosedVolumeMl(mesh);
  }
  r.volume_after_ml = volume_ml;
  return r;
}

}  // namespace osteon::mesh
