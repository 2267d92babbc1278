#include "mesh/BoneMeshing.h"

#include <algorithm>
#include <optional>

#include "common/Text.h"
#include "mesh/KeepVolume.h"
#include "mesh/MarchingCubes.h"
#include "mesh/MeshMetrics.h"
#include "mesh/OwnSide.h"

namespace osteon::mesh {

Status validate(const BoneMeshParams& p) {
  if (Status s = validate(p.smoothing); !s) return s;
  if (!(p.contact_gap_voxels >= 0 && p.contact_gap_voxels <= 2))
    return badInput("mesh: the contact gap must be within 0 … 2 voxels, got " + formatNumber(p.contact_gap_voxels));
  return validate(p.simplification);
}

Expected<BoneMeshes> marchBones(const LabelledVolume& labels, const BoneMeshParams& params) {
  if (Status s = validate(params); !s) return s.error();
  for (const std::string& name : params.labels)
    if (!labels.table.findByName(name)) {
      std::string names;
      for (const LabelInfo& l : labels.table.labels) names += (names.empty() ? "" : ", ") + l.name;
      return badInput("no bone named '" + name + "' (the labels are: " + names + ")");
    }
  LabelTable table;
  for (const LabelInfo& l : labels.table.labels)
    if (params.labels.empty() || std::count(params.labels.begin(), params.labels.end(), l.name))
      table.labels.push_back(l);
  BoneMeshes out;
  const std::vector<LabelBox> boxes = labelBoxes(labels.image);
  out.meshes = meshLabels(labels.image, table.labels, boxes);
  const std::vector<int64_t> counts = countLabels(labels.image);
  for (size_t n = 0; n < out.meshes.size(); ++n) {
    BoneMeshStats st;
    st.name = out.meshes[n].name;
    st.label_value = table.labels[n].value;
    st.box = boxes[st.label_value];
    st.marching_cubes_triangles = out.meshes[n].triangleCount();
    st.voxel_volume_ml =
        static_cast<double>(counts[table.labels[n].value]) * labels.image.geometry.voxelVolumeMm3() / 1000.0;
    out.stats.push_back(st);
  }
  return out;
}

void finishBoneMesh(TriangleMesh& mesh, BoneMeshStats& stats, const BoneMeshParams& params, const LabelImage& labels) {
  stats.volume_before_smoothing_ml = enclosedVolumeMl(mesh);
  (void)smoothMesh(mesh, params.smoothing);  // params were validated by marchBones
  const Vec3& spacing = labels.geometry.spacing_mm;
  const double finest_mm = std::min({spacing[0], spacing[1], spacing[2]});
  const double gap_mm = params.contact_gap_voxels * finest_mm;
  std::optional<OwnSideField> own_side;
  if (gap_mm > 0) own_side.emplace(labels, stats.label_value, stats.box);
  // Out only where no other label lies within the side field's margin: a vertex
  // moves a few hundredths of a millimetre, and so do its triangles, however long.
  auto mayMove = [&](const Point3f& p, double offset_mm) {
    return !own_side || !own_side->touchesOthers() || offset_mm <= 0 || own_side->farFromOthers({p[0], p[1], p[2]});
  };
  auto keepVoxelVolume = [&] {
    if (params.keep_voxel_volume) keepVolume(mesh, stats.voxel_volume_ml, 0.5 * finest_mm, mayMove);
  };
  auto keepApart = [&] {
    if (own_side) stats.vertices_kept_on_own_side += keepOnOwnSide(mesh, *own_side, gap_mm);
  };
  keepVoxelVolume();
  keepApart();
  stats.volume_after_smoothing_ml = enclosedVolumeMl(mesh);
  stats.simplification = *simplifyMesh(mesh, params.simplification);  // validated by marchBones
  // Simplification moves the surface a little, and its longer edges can cut the
  // corner of the gap, so that the second hold takes some volume: twice more.
  for (int pass = 0; pass < 2; ++pass) {
    keepVoxelVolume();
    keepApart();
  }
}

Expected<BoneMeshes> meshBones(const LabelledVolume& labels, const BoneMeshParams& params) {
  auto bones = marchBones(labels, params);
  if (!bones) return bones.error();
  for (size_t n = 0; n < bones->meshes.size(); ++n)
    finishBoneMesh(bones->meshes[n], bones->stats[n], params, labels.image);
  return bones;
}

}  // namespace osteon::mesh
