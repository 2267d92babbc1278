#pragma once
// Mesh simplification by meshoptimizer's quadric edge collapse.

#include "common/Expected.h"
#include "common/TriangleMesh.h"

namespace osteon::mesh {

struct SimplificationParams {
  double target_ratio = 1.0;  // keep this fraction of the triangles, (0, 1]; 1 = no simplification
  double max_error_mm = 0.0;  // stop before any vertex moves further than this; 0 = only the ratio counts
};

// target_ratio outside (0, 1] or a negative max_error_mm is refused, by name.
Status validate(const SimplificationParams& params);

struct SimplificationResult {
  size_t triangles_before = 0, triangles_after = 0;
  double error_mm = 0;           // meshoptimizer's estimate of the largest deviation
  size_t fragments_removed = 0;  // tiny closed pieces the collapses pinched off
  int retries = 0;               // results refused because they were no longer closed
};

// Simplifies in place and drops vertices no triangle uses any more. A closed mesh
// has no border for the collapses to move, and the two artefacts they can leave
// (triangle pairs folded back to back, tiny pinched-off bubbles) are removed, so
// watertight stays watertight: a result that is not closed is refused and a
// milder reduction tried (see `retries`). Parameters outside validate()'s ranges
// are refused and the mesh left as it was. An empty mesh stays empty. Reentrant:
// separate meshes may be simplified on separate threads.
[[nodiscard]] Expected<SimplificationResult> simplifyMesh(TriangleMesh& mesh, const SimplificationParams& params);

}  // namespace osteon::mesh
