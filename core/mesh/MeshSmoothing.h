#pragma once
// Mesh smoothing: Laplacian (as in the paper) and Taubin λ|μ, which does not shrink.

#include "common/TriangleMesh.h"

namespace osteon::mesh {

enum class SmoothingMethod { None, Laplacian, Taubin };

struct MeshSmoothingParams {
  SmoothingMethod method = SmoothingMethod::Taubin;
  int iterations = 20;   // Laplacian: steps; Taubin: λ|μ pairs of steps
  double lambda = 0.5;   // weight of the step towards the neighbours' mean, (0, 1]
  double mu = -0.53;     // Taubin's inflating step, negative, |mu| > lambda
};

// Moves every vertex towards the mean of its neighbours (umbrella operator),
// in place; topology is unchanged. Vertices are spread over all cores.
void smoothMesh(TriangleMesh& mesh, const MeshSmoothingParams& params);

const char* toString(SmoothingMethod method);

}  // namespace osteon::mesh
