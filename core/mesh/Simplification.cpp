#include "mesh/Simplification.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <unordered_map>
#include <vector>

#include <meshoptimizer.h>

#include "common/Text.h"
#include "mesh/MeshMetrics.h"

namespace osteon::mesh {
namespace {

// A collapse next to a thin spot can fold two triangles onto the same three
// vertices, back to back: a sliver of zero volume that makes their edges
// non-manifold. Such pairs are dropped; they hold no surface.
void removeFoldedPairs(std::vector<uint32_t>& indices) {
  struct Keyed {
    std::array<uint32_t, 3> sorted;
    size_t triangle;
  };
  std::vector<Keyed> keyed;
  keyed.reserve(indices.size() / 3);
  for (size_t t = 0; t + 2 < indices.size(); t += 3) {
    std::array<uint32_t, 3> k{indices[t], indices[t + 1], indices[t + 2]};
    std::sort(k.begin(), k.end());
    keyed.push_back({k, t / 3});
  }
  std::sort(keyed.begin(), keyed.end(), [](const Keyed& a, const Keyed& b) { return a.sorted < b.sorted; });
  std::vector<bool> drop(keyed.size(), false);
  for (size_t i = 0; i < keyed.size();) {
    size_t j = i;
    while (j < keyed.size() && keyed[j].sorted == keyed[i].sorted) ++j;
    if (j - i >= 2)
      for (size_t m = i; m < j; ++m) drop[keyed[m].triangle] = true;
    i = j;
  }
  size_t out = 0;
  for (size_t t = 0; t < drop.size(); ++t)
    if (!drop[t])
      for (int e = 0; e < 3; ++e) indices[out++] = indices[3 * t + static_cast<size_t>(e)];
  indices.resize(out);
}

// Collapses can also pinch off tiny closed bubbles (a few triangles around no
// volume). Components under 1 % of the largest one's triangles are dropped;
// returns how many.
size_t removePinchedFragments(std::vector<uint32_t>& indices, size_t vertex_count) {
  std::vector<uint32_t> parent(vertex_count);
  for (uint32_t v = 0; v < vertex_count; ++v) parent[v] = v;
  auto find = [&](uint32_t a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  };
  for (size_t t = 0; t + 2 < indices.size(); t += 3) {
    parent[find(indices[t])] = find(indices[t + 1]);
    parent[find(indices[t + 1])] = find(indices[t + 2]);
  }
  std::vector<size_t> triangles(vertex_count, 0);
  for (size_t t = 0; t + 2 < indices.size(); t += 3) ++triangles[find(indices[t])];
  const size_t largest = *std::max_element(triangles.begin(), triangles.end());
  size_t out = 0, dropped = 0;
  std::vector<bool> counted(vertex_count, false);
  for (size_t t = 0; t + 2 < indices.size(); t += 3) {
    const uint32_t root = find(indices[t]);
    if (100 * triangles[root] < largest) {
      if (!counted[root]) counted[root] = true, ++dropped;
      continue;
    }
    for (int e = 0; e < 3; ++e) indices[out++] = indices[t + static_cast<size_t>(e)];
  }
  indices.resize(out);
  return dropped;
}

// Collapses inside a flat region (a bone's cut end at the volume's face) can leave
// triangles whose three vertices lie on one line. Each such sliver's longest edge
// is flipped with the neighbouring triangle across it: (u, v, w) and (v, u, x)
// become (w, u, x) and (x, v, w), which keeps the mesh closed and oriented.
void flipSlivers(std::vector<uint32_t>& indices, const std::vector<Point3f>& positions) {
  auto sliverEdge = [&](size_t t) -> int {
    const Point3f* p[3] = {&positions[indices[t]], &positions[indices[t + 1]], &positions[indices[t + 2]]};
    double longest = 0, n[3];
    int edge = 0;
    double u[3], w[3];
    for (int a = 0; a < 3; ++a) u[a] = (*p[1])[a] - (*p[0])[a], w[a] = (*p[2])[a] - (*p[0])[a];
    n[0] = u[1] * w[2] - u[2] * w[1], n[1] = u[2] * w[0] - u[0] * w[2], n[2] = u[0] * w[1] - u[1] * w[0];
    for (int e = 0; e < 3; ++e) {
      const Point3f &a = *p[e], &b = *p[(e + 1) % 3];
      const double l = std::pow(a[0] - b[0], 2) + std::pow(a[1] - b[1], 2) + std::pow(a[2] - b[2], 2);
      if (l > longest) longest = l, edge = e;
    }
    const double twice_area = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    return twice_area <= 1e-6 * longest ? edge : -1;
  };
  for (int pass = 0; pass < 8; ++pass) {
    std::unordered_map<uint64_t, size_t> triangle_of;  // directed edge → triangle start
    auto key = [](uint32_t a, uint32_t b) { return (uint64_t{a} << 32) | b; };
    for (size_t t = 0; t + 2 < indices.size(); t += 3)
      for (int e = 0; e < 3; ++e) triangle_of[key(indices[t + e], indices[t + (e + 1) % 3])] = t;
    bool flipped = false;
    for (size_t t = 0; t + 2 < indices.size(); t += 3) {
      const int e = sliverEdge(t);
      if (e < 0) continue;
      const uint32_t u = indices[t + e], v = indices[t + (e + 1) % 3], w = indices[t + (e + 2) % 3];
      auto across = triangle_of.find(key(v, u));
      if (across == triangle_of.end()) continue;
      const size_t t2 = across->second;
      uint32_t x = 0;
      for (int f = 0; f < 3; ++f)
        if (indices[t2 + f] != u && indices[t2 + f] != v) x = indices[t2 + f];
      if (x == w || triangle_of.count(key(w, x)) || triangle_of.count(key(x, w))) continue;
      indices[t] = w, indices[t + 1] = u, indices[t + 2] = x;
      indices[t2] = x, indices[t2 + 1] = v, indices[t2 + 2] = w;
      for (size_t tri : {t, t2})
        for (int f = 0; f < 3; ++f) triangle_of[key(indices[tri + f], indices[tri + (f + 1) % 3])] = tri;
      triangle_of.erase(key(u, v));
      triangle_of.erase(key(v, u));
      flipped = true;
    }
    if (!flipped) break;
  }
}

}  // namespace

Status validate(const SimplificationParams& p) {
  if (!(p.target_ratio > 0 && p.target_ratio <= 1))
    return badInput("mesh simplification: the triangle ratio must be in (0, 1], got " + formatNumber(p.target_ratio));
  if (!(p.max_error_mm >= 0)) return badInput("mesh simplification: the error must not be negative");
  return {};
}

Expected<SimplificationResult> simplifyMesh(TriangleMesh& mesh, const SimplificationParams& params) {
  if (Status s = validate(params); !s) return s.error();
  SimplificationResult result;
  result.triangles_before = result.triangles_after = mesh.triangleCount();
  if (mesh.indices.empty() || (params.target_ratio >= 1.0 && params.max_error_mm <= 0)) return result;
  const float* positions = mesh.positions.front().data();
  const size_t stride = sizeof(Point3f);
  // meshoptimizer's errors are relative to the mesh's extent.
  const float scale = meshopt_simplifyScale(positions, mesh.positions.size(), stride);
  const float target_error =
      params.max_error_mm > 0 ? static_cast<float>(params.max_error_mm) / scale : std::numeric_limits<float>::max();
  // Where the bone is thinner than the triangles about to be made (a scapula or an
  // iliac wing at 3 mm slices), a collapse can join the two sides into a
  // non-manifold edge. A result that is no longer closed is refused and the
  // reduction halved, up to five times; if none stays closed, the mesh is kept.
  const bool was_closed = edgeTopology(mesh.indices).watertight();
  double ratio = params.target_ratio;
  std::vector<uint32_t> simplified;
  float relative_error = 0;
  for (int attempt = 0; attempt < 5; ++attempt, ratio = 1.0 - (1.0 - ratio) / 2) {
    const size_t target_indices =
        ratio >= 1.0 ? mesh.indices.size()
                     : static_cast<size_t>(std::llround(ratio * static_cast<double>(mesh.triangleCount()))) * 3;
    simplified.assign(mesh.indices.size(), 0);
    const size_t count =
        meshopt_simplify(simplified.data(), mesh.indices.data(), mesh.indices.size(), positions, mesh.positions.size(),
                         stride, target_indices, target_error, 0, &relative_error);
    simplified.resize(count);
    removeFoldedPairs(simplified);
    result.fragments_removed = removePinchedFragments(simplified, mesh.positions.size());
    flipSlivers(simplified, mesh.positions);
    if (!was_closed || edgeTopology(simplified).watertight()) break;
    ++result.retries;
    if (attempt == 4) {
      simplified = mesh.indices;
      relative_error = 0;
    }
  }
  // Keep only the vertices still in use, in their order of first use.
  std::vector<uint32_t> remap(mesh.positions.size());
  const size_t vertices =
      meshopt_optimizeVertexFetchRemap(remap.data(), simplified.data(), simplified.size(), mesh.positions.size());
  std::vector<Point3f> kept(vertices);
  meshopt_remapVertexBuffer(kept.data(), mesh.positions.data(), mesh.positions.size(), stride, remap.data());
  meshopt_remapIndexBuffer(simplified.data(), simplified.data(), simplified.size(), remap.data());
  mesh.positions = std::move(kept);
  mesh.indices = std::move(simplified);
  result.triangles_after = mesh.triangleCount();
  result.error_mm = static_cast<double>(relative_error) * scale;
  return result;
}

}  // namespace osteon::mesh
