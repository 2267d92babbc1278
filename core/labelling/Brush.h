#pragma once
// Where a brush stroke lands: the voxels whose centres lie within its radius of
// its centre, in 3D (a sphere) or in the one slice through the centre (a disc),
// as 3D Slicer's Paint effect does. A stroke dragged with the mouse goes on
// through `path_lps_mm`: every point of the segments from the centre through the
// path's points is a centre too, so a fast drag leaves no gaps.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "common/Volume.h"

namespace osteon::labelling {

enum class BrushShape { Disc, Sphere };

struct BrushStroke {
  Vec3 centre_lps_mm{0, 0, 0};
  double radius_mm = 5;  // > 0
  BrushShape shape = BrushShape::Sphere;
  int slice_axis = 2;               // Disc: the slice lies across this index axis (2: axial for an axial CT)
  std::vector<Vec3> path_lps_mm{};  // where the stroke went on to, in order; empty: one dab
};

// Which voxels a stroke may change, as 3D Slicer's masked painting limits it (a
// threshold brush: those whose CT value lies in a range); unset: all under it.
struct VoxelMask {
  std::function<bool(int64_t offset)> holds;
  std::string name;  // said in the step's name: "within 200 … 1900 HU"
};

// Offsets of the voxels under the stroke, in increasing order; empty when the
// stroke lies wholly outside the volume.
std::vector<int64_t> voxelsUnder(const VolumeGeometry& geometry, const BrushStroke& stroke);

}  // namespace osteon::labelling
