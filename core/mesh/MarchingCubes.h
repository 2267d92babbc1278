#pragma once
// Marching cubes: closed, crack-free, consistently oriented indexed meshes.
//
// The case table is built once from one rule applied to each cube face: on a face
// whose four corners alternate inside/outside, the inside corners are joined. Two
// cubes sharing a face therefore cut it the same way, so the surface has no
// cracks; the cut segments of a cube close into loops, and each loop becomes a fan
// of triangles (around an extra centre vertex where a fan's diagonal could meet a
// neighbouring cube's). Every edge crossing gets one vertex, shared by all the
// cubes around that edge. Normals point from inside to outside.

#include <cstdint>
#include <vector>

#include "common/LabelTable.h"
#include "common/TriangleMesh.h"
#include "common/Volume.h"

namespace osteon::mesh {

// The surface of one label, computed inside the label's bounding box with a
// one-voxel margin of outside all round (so it is closed even where the label
// touches the volume's faces, as if an empty slice were added above and below).
// Vertices sit half-way along the edges between label and non-label voxel centres.
// Positions are LPS mm. Named and coloured from `info`.
TriangleMesh meshLabel(const LabelImage& labels, const LabelInfo& info);

// A label value's bounding box in voxel indices (empty: hi < lo).
struct LabelBox {
  Index3 lo{0, 0, 0}, hi{-1, -1, -1};
  bool empty() const { return hi[0] < lo[0]; }
};

// The bounding box of every label value 0–255, in one pass over the volume:
// slices in parallel, runs of eight background voxels skipped a word at a time.
std::vector<LabelBox> labelBoxes(const LabelImage& labels, unsigned threads = 0);

// meshLabel for every label of the table, labels spread over `threads` workers
// (0 = one per core); result in table order.
std::vector<TriangleMesh> meshLabels(const LabelledVolume& labels, unsigned threads = 0);
std::vector<TriangleMesh> meshLabels(const LabelImage& image, const std::vector<LabelInfo>& labels,
                                     unsigned threads = 0);
// The same with the boxes labelBoxes() gave.
std::vector<TriangleMesh> meshLabels(const LabelImage& image, const std::vector<LabelInfo>& labels,
                                     const std::vector<LabelBox>& boxes, unsigned threads = 0);

// Direct isosurfacing of the CT at `iso_hu` (voxels >= iso_hu inside), over the
// whole volume, with linear interpolation along the edges. Closed as above.
TriangleMesh isosurface(const CtVolume& ct, float iso_hu);

}  // namespace osteon::mesh
