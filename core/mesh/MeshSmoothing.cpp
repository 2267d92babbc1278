#include "mesh/MeshSmoothing.h"

#include <algorithm>
#include <vector>

#include "common/Parallel.h"
#include "common/Text.h"

namespace osteon::mesh {
namespace {

// Each vertex's distinct neighbours, compressed: neighbours of v are
// ids[first[v]] … ids[first[v + 1] - 1].
struct Adjacency {
  std::vector<uint32_t> first, ids;
};

Adjacency buildAdjacency(const TriangleMesh& mesh) {
  const size_t n = mesh.positions.size();
  std::vector<uint32_t> degree(n + 1, 0);
  for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3)
    for (int e = 0; e < 3; ++e) degree[mesh.indices[t + e]] += 2;
  Adjacency a;
  a.first.assign(n + 1, 0);
  for (size_t v = 0; v < n; ++v) a.first[v + 1] = a.first[v] + degree[v];
  a.ids.resize(a.first[n]);
  std::vector<uint32_t> fill(a.first.begin(), a.first.end() - 1);
  for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3)
    for (int e = 0; e < 3; ++e) {
      const uint32_t v = mesh.indices[t + e];
      a.ids[fill[v]++] = mesh.indices[t + (e + 1) % 3];
      a.ids[fill[v]++] = mesh.indices[t + (e + 2) % 3];
    }
  // Every edge was listed from both of its triangles: keep each neighbour once.
  std::vector<uint32_t> compact_first(n + 1, 0);
  size_t out = 0;
  for (size_t v = 0; v < n; ++v) {
    auto begin = a.ids.begin() + a.first[v], end = a.ids.begin() + a.first[v + 1];
    std::sort(begin, end);
    end = std::unique(begin, end);
    compact_first[v] = static_cast<uint32_t>(out);
    for (auto it = begin; it != end; ++it) a.ids[out++] = *it;
  }
  compact_first[n] = static_cast<uint32_t>(out);
  a.ids.resize(out);
  a.first = std::move(compact_first);
  return a;
}

void step(const Adjacency& a, const std::vector<Point3f>& from, std::vector<Point3f>& to, float weight) {
  const int64_t n = static_cast<int64_t>(from.size());
  constexpr int64_t kBlock = 8192;
  parallelFor(0, (n + kBlock - 1) / kBlock, [&](int64_t block) {
    const int64_t end = std::min(n, (block + 1) * kBlock);
    for (int64_t v = block * kBlock; v < end; ++v) {
      const uint32_t b = a.first[static_cast<size_t>(v)], e = a.first[static_cast<size_t>(v) + 1];
      const Point3f& p = from[static_cast<size_t>(v)];
      if (b == e) {
        to[static_cast<size_t>(v)] = p;
        continue;
      }
      float sx = 0, sy = 0, sz = 0;
      for (uint32_t i = b; i < e; ++i) {
        const Point3f& q = from[a.ids[i]];
        sx += q[0], sy += q[1], sz += q[2];
      }
      const float inv = 1.0f / static_cast<float>(e - b);
      to[static_cast<size_t>(v)] = {p[0] + weight * (sx * inv - p[0]), p[1] + weight * (sy * inv - p[1]),
                                    p[2] + weight * (sz * inv - p[2])};
    }
  });
}

}  // namespace

const char* toString(SmoothingMethod method) {
  switch (method) {
    case SmoothingMethod::None:
      return "none";
    case SmoothingMethod::Laplacian:
      return "laplacian";
    case SmoothingMethod::Taubin:
      return "taubin";
  }
  return "?";
}

Status validate(const MeshSmoothingParams& s) {
  if (s.iterations < 0) return badInput("mesh smoothing: iterations must not be negative");
  if (s.method != SmoothingMethod::None && (s.lambda <= 0 || s.lambda > 1))
    return badInput("mesh smoothing: lambda must be in (0, 1], got " + formatNumber(s.lambda));
  if (s.method == SmoothingMethod::Taubin && (s.mu >= 0 || -s.mu < s.lambda))
    return badInput("mesh smoothing: Taubin needs mu < 0 with |mu| > lambda, got mu " + formatNumber(s.mu));
  return {};
}

Status smoothMesh(TriangleMesh& mesh, const MeshSmoothingParams& params) {
  if (Status s = validate(params); !s) return s;
  if (params.method == SmoothingMethod::None || params.iterations == 0 || mesh.positions.empty()) return {};
  const Adjacency adjacency = buildAdjacency(mesh);
  std::vector<Point3f> other(mesh.positions.size());
  for (int i = 0; i < params.iterations; ++i) {
    step(adjacency, mesh.positions, other, static_cast<float>(params.lambda));
    mesh.positions.swap(other);
    if (params.method == SmoothingMethod::Taubin) {
      step(adjacency, mesh.positions, other, static_cast<float>(params.mu));
      mesh.positions.swap(other);
    }
  }
  return {};
}

}  // namespace osteon::mesh
