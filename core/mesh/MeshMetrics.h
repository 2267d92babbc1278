#pragma once
// What a mesh is: closed or not, how many pieces, its volume and area.

#include <cstdint>
#include <vector>

#include "common/TriangleMesh.h"

namespace osteon::mesh {

struct MeshMetrics {
  int64_t vertices = 0;  // referenced by at least one triangle
  int64_t triangles = 0;
  int64_t edges = 0;                 // undirected
  int64_t boundary_edges = 0;        // in one triangle only
  int64_t non_manifold_edges = 0;    // in three or more
  int64_t misoriented_edges = 0;     // two triangles that run the edge the same way
  int64_t degenerate_triangles = 0;  // repeated vertex or zero area
  int64_t components = 0;            // connected through shared vertices
  int64_t euler_characteristic = 0;  // V − E + F
  double volume_ml = 0;              // signed, by the divergence theorem; > 0 for outward normals
  double area_mm2 = 0;

  // Each edge in exactly two triangles, run in opposite directions.
  bool watertight() const { return boundary_edges == 0 && non_manifold_edges == 0 && misoriented_edges == 0; }
};

MeshMetrics measure(const TriangleMesh& mesh);

// The edge counts of measure() from the triangles alone (no positions needed).
struct EdgeTopology {
  int64_t edges = 0, boundary_edges = 0, non_manifold_edges = 0, misoriented_edges = 0;
  bool watertight() const { return boundary_edges == 0 && non_manifold_edges == 0 && misoriented_edges == 0; }
};
EdgeTopology edgeTopology(const std::vector<uint32_t>& indices);

// Signed enclosed volume in mL (mm³ / 1000).
double enclosedVolumeMl(const TriangleMesh& mesh);

}  // namespace osteon::mesh
