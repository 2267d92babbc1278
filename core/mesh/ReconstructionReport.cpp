#include "mesh/ReconstructionReport.h"

#include <chrono>
#include <cmath>

#include "mesh/MarchingCubes.h"

namespace osteon::mesh {
namespace {

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

SurfaceCount count(const std::vector<TriangleMesh>& meshes) {
  SurfaceCount c;
  for (const TriangleMesh& m : meshes)
    c.points += static_cast<int64_t>(m.positions.size()), c.triangles += static_cast<int64_t>(m.triangleCount());
  return c;
}

// Triangles of the direct surface whose centroid has no labelled voxel within one
// voxel: the noise fragments, the table, vessels with contrast, and so on.
int64_t trianglesOffBone(const TriangleMesh& surface, const LabelImage& labels) {
  const VolumeGeometry& g = labels.geometry;
  int64_t off = 0;
  for (size_t t = 0; t + 2 < surface.indices.size(); t += 3) {
    Vec3 c{0, 0, 0};
    for (int e = 0; e < 3; ++e)
      for (int a = 0; a < 3; ++a) c[a] += surface.positions[surface.indices[t + e]][a] / 3.0;
    const Index3 v = nearestVoxel(g, c);
    bool near = false;
    for (int64_t dk = -1; dk <= 1 && !near; ++dk)
      for (int64_t dj = -1; dj <= 1 && !near; ++dj)
        for (int64_t di = -1; di <= 1 && !near; ++di) {
          const Index3 n{v[0] + di, v[1] + dj, v[2] + dk};
          near = g.contains(n) && labels.at(n[0], n[1], n[2]) != 0;
        }
    off += !near;
  }
  return off;
}

}  // namespace

Expected<ReconstructionReport> makeReconstructionReport(const CtVolume& ct, const LabelledVolume& labels, float iso_hu,
                                                        const BoneMeshParams& params, const LabelledVolume* truth) {
  if (!ct.geometry.sameGrid(labels.image.geometry))
    return badInput("the CT and the label volume are on different grids (size, spacing, origin or direction differ)");
  if (truth && !truth->image.geometry.sameGrid(labels.image.geometry))
    return badInput("the truth labels are on another grid than the labels (size, spacing, origin or direction differ)");
  ReconstructionReport r;
  r.iso_hu = iso_hu;
  auto start = std::chrono::steady_clock::now();
  const TriangleMesh direct = isosurface(ct, iso_hu);
  r.seconds_direct = secondsSince(start);
  r.direct = count({direct});
  r.direct_components = measure(direct).components;
  r.direct_triangles_off_bone = trianglesOffBone(direct, labels.image);

  start = std::chrono::steady_clock::now();
  auto bones = marchBones(labels, params);
  if (!bones) return bones.error();
  const std::vector<TriangleMesh> raw = bones->meshes;
  for (size_t n = 0; n < bones->meshes.size(); ++n)
    finishBoneMesh(bones->meshes[n], bones->stats[n], params, labels.image);
  r.seconds_bones = secondsSince(start);
  r.segmented = count(raw);
  r.finished = count(bones->meshes);
  const auto reduction = [&](const SurfaceCount& c) {
    return r.direct.triangles == 0
               ? 0.0
               : 100.0 * (1.0 - static_cast<double>(c.triangles) / static_cast<double>(r.direct.triangles));
  };
  r.reduction_pct = reduction(r.segmented);
  r.finished_reduction_pct = reduction(r.finished);
  for (size_t n = 0; n < raw.size(); ++n) {
    BoneReport b;
    b.name = raw[n].name;
    b.raw = measure(raw[n]);
    b.finished = measure(bones->meshes[n]);
    b.voxel_volume_ml = bones->stats[n].voxel_volume_ml;
    if (const LabelInfo* same = truth ? truth->table.findByName(b.name) : nullptr)
      b.to_truth = vertexToSurfaceDistance(bones->meshes[n], meshLabel(truth->image, *same));
    r.bones.push_back(b);
  }
  return r;
}

}  // namespace osteon::mesh
