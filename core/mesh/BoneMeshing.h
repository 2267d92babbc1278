#pragma once
// Label volume → one finished mesh per bone: marching cubes, smoothing,
// simplification. What `osteon mesh`, `osteon report` and the OSG plugin share.

#include <string>
#include <vector>

#include "common/Expected.h"
#include "common/LabelTable.h"
#include "common/TriangleMesh.h"
#include "mesh/MarchingCubes.h"
#include "mesh/MeshSmoothing.h"
#include "mesh/Simplification.h"

namespace osteon::mesh {

struct BoneMeshParams {
  MeshSmoothingParams smoothing;                  // default Taubin, 20 λ|μ iterations
  SimplificationParams simplification{0.2, 0.0};  // keep 20 % of the triangles
  // Meshes of labels that touch are held this far apart (in finest voxel
  // spacings), each on its own side of the labels' shared boundary, after
  // smoothing and again after simplification (mesh/OwnSide.h); 0 = not held.
  double contact_gap_voxels = 0.25;
  // After smoothing and again after simplification, each mesh's surface is moved
  // out along its normals until it holds its voxels' volume (mesh/KeepVolume.h),
  // except where that would bring it nearer a touching bone than the gap.
  bool keep_voxel_volume = true;
  std::vector<std::string> labels;  // bone names to mesh; empty = all
};

struct BoneMeshStats {
  std::string name;
  uint8_t label_value = 0;
  LabelBox box;  // the label's, in voxel indices
  size_t marching_cubes_triangles = 0;
  double voxel_volume_ml = 0;
  double volume_before_smoothing_ml = 0;
  double volume_after_smoothing_ml = 0;
  size_t vertices_kept_on_own_side = 0;  // moved back from a touching bone (both passes)
  SimplificationResult simplification;
};

struct BoneMeshes {
  std::vector<TriangleMesh> meshes;  // in label order, only the bones asked for
  std::vector<BoneMeshStats> stats;
};

// Errors: a bone name in params.labels that the table lacks (naming it and the
// names there are), bad smoothing or simplification values.
Expected<BoneMeshes> meshBones(const LabelledVolume& labels, const BoneMeshParams& params);

// The two halves of meshBones, for callers that also want the meshes in between
// (the report). marchBones: marching cubes of the bones params.labels names, with
// each one's voxel volume in stats; finishBoneMesh: smoothing and simplification
// of one of them, in place (kept on its own side of the labels it touches in
// `labels`), completing its stats.
Expected<BoneMeshes> marchBones(const LabelledVolume& labels, const BoneMeshParams& params);
void finishBoneMesh(TriangleMesh& mesh, BoneMeshStats& stats, const BoneMeshParams& params, const LabelImage& labels);

Status validate(const BoneMeshParams& params);

}  // namespace osteon::mesh
