#pragma once
// Gives a finished mesh back the volume of its voxels. Marching cubes of a label
// cut every convex corner of the voxels, and smoothing rounds them further: at
// 3 mm slices a thin rib's mesh held 19 % less than its voxels. Moving the surface
// out along its normals by one offset, chosen so that the enclosed volume equals
// the voxels', puts that back evenly instead of where the slices happened to cut.

#include <functional>

#include "common/TriangleMesh.h"

namespace osteon::mesh {

struct VolumeRestoration {
  double volume_before_ml = 0, volume_after_ml = 0;
  double offset_mm = 0;      // in total, along the outward normals (< 0: moved in)
  size_t vertices_held = 0;  // that may_move refused in the last round
};

// Moves the vertices along their area-weighted normals until the enclosed volume
// is target_ml (a few rounds; each offset at most max_step_mm). may_move(p,
// offset_mm) says whether the vertex at p may move by that offset (e.g. not
// towards a touching bone); those held are left where they are and the others
// make up for them. A mesh that is not closed, or with no area, is left alone.
using MayMove = std::function<bool(const Point3f& p, double offset_mm)>;
VolumeRestoration keepVolume(TriangleMesh& mesh, double target_ml, double max_step_mm, const MayMove& may_move);

}  // namespace osteon::mesh
