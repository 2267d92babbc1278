#pragma once
// The paper's Table 1: direct isosurfacing of the raw CT against isosurfacing
// after segmentation, and what each bone's mesh is.

#include <optional>
#include <string>
#include <vector>

#include "common/Expected.h"
#include "common/LabelTable.h"
#include "mesh/BoneMeshing.h"
#include "mesh/MeshDistance.h"
#include "mesh/MeshMetrics.h"

namespace osteon::mesh {

struct SurfaceCount {
  int64_t points = 0, triangles = 0;
};

struct BoneReport {
  std::string name;
  MeshMetrics raw;       // marching cubes of the label
  MeshMetrics finished;  // after smoothing and simplification
  double voxel_volume_ml = 0;
  // With truth labels: from the finished mesh's vertices to the surface of the
  // truth label of the same name (its marching cubes).
  std::optional<SurfaceDistance> to_truth;
};

struct ReconstructionReport {
  float iso_hu = 0;
  SurfaceCount direct;  // the raw CT isosurfaced at iso_hu
  int64_t direct_components = 0;
  int64_t direct_triangles_off_bone = 0;  // centroid farther than one voxel from every label
  SurfaceCount segmented;                 // marching cubes of the labels
  SurfaceCount finished;                  // after smoothing and simplification
  double reduction_pct = 0;               // triangles: segmented vs direct
  double finished_reduction_pct = 0;      // finished vs direct
  std::vector<BoneReport> bones;
  double seconds_direct = 0, seconds_bones = 0;
};

// `ct` and `labels` (and `truth`, when given) must share one grid; a bone the
// truth does not name gets no distance.
Expected<ReconstructionReport> makeReconstructionReport(const CtVolume& ct, const LabelledVolume& labels, float iso_hu,
                                                        const BoneMeshParams& params,
                                                        const LabelledVolume* truth = nullptr);

}  // namespace osteon::mesh
