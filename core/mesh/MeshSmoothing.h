#pragma once
// Mesh smoothing: Laplacian (as in the paper) and Taubin λ|μ, which does not shrink.

#include "common/Expected.h"
#include "common/TriangleMesh.h"

namespace osteon::mesh {

enum class SmoothingMethod { None, Laplacian, Taubin };

struct MeshSmoothingParams {
  SmoothingMethod method = SmoothingMethod::Taubin;
  int iterations = 20;  // Laplacian: steps; Taubin: λ|μ pairs of steps
  double lambda = 0.5;  // weight of the step towards the neighbours' mean, (0, 1]
  double mu = -0.53;    // Taubin's inflating step, negative, |mu| > lambda
};

// The ranges above: iterations ≥ 0; λ in (0, 1] unless None; Taubin: μ < 0 and
// |μ| > λ (else it shrinks, or grows without bound). Errors name the parameter.
Status validate(const MeshSmoothingParams& params);

// Moves every vertex towards the mean of its neighbours (umbrella operator),
// in place, positions in the mesh's own units; topology is unchanged. Params
// outside validate()'s ranges are refused and the mesh left as it was. Vertices
// are spread over all cores; one mesh must not be smoothed from two threads.
[[nodiscard]] Status smoothMesh(TriangleMesh& mesh, const MeshSmoothingParams& params);

const char* toString(SmoothingMethod method);

}  // namespace osteon::mesh
