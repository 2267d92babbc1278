#include "mesh/MeshMetrics.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

namespace osteon::mesh {
namespace {

struct DirectedEdge {
  uint32_t low, high;
  bool forward;  // low → high in its triangle
  bool operator<(const DirectedEdge& o) const { return low != o.low ? low < o.low : high < o.high; }
};

uint32_t findRoot(std::vector<uint32_t>& parent, uint32_t a) {
  while (parent[a] != a) a = parent[a] = parent[parent[a]];
  return a;
}

}  // namespace

EdgeTopology edgeTopology(const std::vector<uint32_t>& indices) {
  std::vector<DirectedEdge> edges;
  edges.reserve(indices.size());
  for (size_t t = 0; t + 2 < indices.size(); t += 3)
    for (int e = 0; e < 3; ++e) {
      const uint32_t p = indices[t + static_cast<size_t>(e)], q = indices[t + static_cast<size_t>((e + 1) % 3)];
      edges.push_back({std::min(p, q), std::max(p, q), p < q});
    }
  std::sort(edges.begin(), edges.end());
  EdgeTopology topology;
  for (size_t i = 0; i < edges.size();) {
    size_t j = i;
    int forward = 0;
    while (j < edges.size() && edges[j].low == edges[i].low && edges[j].high == edges[i].high)
      forward += edges[j++].forward;
    const size_t count = j - i;
    ++topology.edges;
    if (count == 1)
      ++topology.boundary_edges;
    else if (count > 2)
      ++topology.non_manifold_edges;
    else if (forward != 1)
      ++topology.misoriented_edges;
    i = j;
  }
  return topology;
}

double enclosedVolumeMl(const TriangleMesh& mesh) {
  double six_volume = 0;
  for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const Point3f& a = mesh.positions[mesh.indices[t]];
    const Point3f& b = mesh.positions[mesh.indices[t + 1]];
    const Point3f& c = mesh.positions[mesh.indices[t + 2]];
    six_volume += static_cast<double>(a[0]) * (static_cast<double>(b[1]) * c[2] - static_cast<double>(b[2]) * c[1]) -
                  static_cast<double>(a[1]) * (static_cast<double>(b[0]) * c[2] - static_cast<double>(b[2]) * c[0]) +
                  static_cast<double>(a[2]) * (static_cast<double>(b[0]) * c[1] - static_cast<double>(b[1]) * c[0]);
  }
  return six_volume / 6.0 / 1000.0;
}

MeshMetrics measure(const TriangleMesh& mesh) {
  MeshMetrics m;
  m.triangles = static_cast<int64_t>(mesh.triangleCount());
  std::vector<uint32_t> parent(mesh.positions.size());
  std::iota(parent.begin(), parent.end(), 0u);
  std::vector<bool> used(mesh.positions.size(), false);
  for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const uint32_t v[3] = {mesh.indices[t], mesh.indices[t + 1], mesh.indices[t + 2]};
    const Point3f &a = mesh.positions[v[0]], &b = mesh.positions[v[1]], &c = mesh.positions[v[2]];
    const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, w[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    const double n[3] = {u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
    const double area = 0.5 * std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    m.area_mm2 += area;
    if (v[0] == v[1] || v[1] == v[2] || v[0] == v[2] || area <= 1e-12) ++m.degenerate_triangles;
    for (int e = 0; e < 3; ++e) {
      const uint32_t p = v[e], q = v[(e + 1) % 3];
      parent[findRoot(parent, p)] = findRoot(parent, q);
      used[p] = true;
    }
  }
  const EdgeTopology topology = edgeTopology(mesh.indices);
  m.edges = topology.edges;
  m.boundary_edges = topology.boundary_edges;
  m.non_manifold_edges = topology.non_manifold_edges;
  m.misoriented_edges = topology.misoriented_edges;
  for (uint32_t v = 0; v < parent.size(); ++v)
    if (used[v]) {
      ++m.vertices;
      m.components += findRoot(parent, v) == v;
    }
  m.euler_characteristic = m.vertices - m.edges + m.triangles;
  m.volume_ml = enclosedVolumeMl(mesh);
  return m;
}

}  // namespace osteon::mesh
