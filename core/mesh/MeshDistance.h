#pragma once
// How far apart two surfaces are.

#include "common/TriangleMesh.h"

namespace osteon::mesh {

struct SurfaceDistance {
  double mean_mm = 0;  // over the vertices of the first mesh
  double p95_mm = 0;   // 95 % of them are this close or closer
  double max_mm = 0;
};

// Distance from every vertex of `from` to the nearest point of any triangle of
// `to` (exact point–triangle distance; triangles bucketed in a uniform grid).
SurfaceDistance vertexToSurfaceDistance(const TriangleMesh& from, const TriangleMesh& to);

// The mean of both directions, the larger 95th percentile and maximum.
SurfaceDistance symmetricDistance(const TriangleMesh& a, const TriangleMesh& b);

}  // namespace osteon::mesh
