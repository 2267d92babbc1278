#include "mesh/MeshDistance.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "common/Parallel.h"

namespace osteon::mesh {
namespace {

struct P {
  double x, y, z;
};
P sub(P a, P b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
double dot(P a, P b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
P at(const Point3f& p) { return {p[0], p[1], p[2]}; }

// Squared distance from p to triangle abc (Ericson, Real-Time Collision Detection, 5.1.5).
double pointTriangle2(P p, P a, P b, P c) {
  const P ab = sub(b, a), ac = sub(c, a), ap = sub(p, a);
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  auto dist2 = [&](P q) {
    const P d = sub(p, q);
    return dot(d, d);
  };
  auto lerp = [](P o, P d, double t) { return P{o.x + t * d.x, o.y + t * d.y, o.z + t * d.z}; };
  if (d1 <= 0 && d2 <= 0) return dist2(a);
  const P bp = sub(p, b);
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return dist2(b);
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return dist2(lerp(a, ab, d1 / (d1 - d3)));
  const P cp = sub(p, c);
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return dist2(c);
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return dist2(lerp(a, ac, d2 / (d2 - d6)));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
    return dist2(lerp(b, sub(c, b), (d4 - d3) / ((d4 - d3) + (d5 - d6))));
  const double denom = 1.0 / (va + vb + vc);
  const double v = vb * denom, w = vc * denom;
  return dist2({a.x + ab.x * v + ac.x * w, a.y + ab.y * v + ac.y * w, a.z + ab.z * v + ac.z * w});
}

}  // namespace

SurfaceDistance vertexToSurfaceDistance(const TriangleMesh& from, const TriangleMesh& to) {
  SurfaceDistance result;
  if (from.positions.empty() || to.indices.empty()) return result;
  // Each triangle is filed in every grid cell its bounding box overlaps; cells are
  // about the mean edge length.
  P lo{1e300, 1e300, 1e300};
  for (const Point3f& q : to.positions)
    lo = {std::min(lo.x, double(q[0])), std::min(lo.y, double(q[1])), std::min(lo.z, double(q[2]))};
  double edge_sum = 0;
  for (size_t t = 0; t + 2 < to.indices.size(); t += 3) {
    const P d = sub(at(to.positions[to.indices[t]]), at(to.positions[to.indices[t + 1]]));
    edge_sum += std::sqrt(dot(d, d));
  }
  const double cell = std::max(edge_sum / static_cast<double>(to.triangleCount()), 1e-3);
  auto cellOf = [&](double v, double origin) { return static_cast<int64_t>(std::floor((v - origin) / cell)); };
  auto key = [](int64_t i, int64_t j, int64_t k) {
    return static_cast<int64_t>((static_cast<uint64_t>(i) << 42) ^ (static_cast<uint64_t>(j) << 21) ^
                                static_cast<uint64_t>(k));
  };
  std::vector<std::pair<int64_t, uint32_t>> filed;
  for (size_t t = 0; t + 2 < to.indices.size(); t += 3) {
    int64_t l[3] = {INT64_MAX, INT64_MAX, INT64_MAX}, h[3] = {INT64_MIN, INT64_MIN, INT64_MIN};
    for (int e = 0; e < 3; ++e) {
      const Point3f& q = to.positions[to.indices[t + e]];
      const int64_t c[3] = {cellOf(q[0], lo.x), cellOf(q[1], lo.y), cellOf(q[2], lo.z)};
      for (int a = 0; a < 3; ++a) l[a] = std::min(l[a], c[a]), h[a] = std::max(h[a], c[a]);
    }
    for (int64_t i = l[0]; i <= h[0]; ++i)
      for (int64_t j = l[1]; j <= h[1]; ++j)
        for (int64_t k = l[2]; k <= h[2]; ++k) filed.push_back({key(i, j, k), static_cast<uint32_t>(t)});
  }
  std::sort(filed.begin(), filed.end());
  std::vector<double> distance(from.positions.size());
  parallelFor(0, static_cast<int64_t>(from.positions.size()), [&](int64_t v) {
    const P p = at(from.positions[static_cast<size_t>(v)]);
    const int64_t ci = cellOf(p.x, lo.x), cj = cellOf(p.y, lo.y), ck = cellOf(p.z, lo.z);
    double best = std::numeric_limits<double>::max();
    // Every point in a cell beyond ring r lies at least r cells from p, so once
    // the best distance is within r cells the search can stop.
    for (int64_t ring = 0; ring < (1 << 20); ++ring) {
      for (int64_t i = ci - ring; i <= ci + ring; ++i)
        for (int64_t j = cj - ring; j <= cj + ring; ++j)
          for (int64_t k = ck - ring; k <= ck + ring; ++k) {
            if (std::max({std::abs(i - ci), std::abs(j - cj), std::abs(k - ck)}) != ring) continue;
            auto it = std::lower_bound(filed.begin(), filed.end(), std::make_pair(key(i, j, k), uint32_t{0}));
            for (; it != filed.end() && it->first == key(i, j, k); ++it) {
              const uint32_t t = it->second;
              best =
                  std::min(best, pointTriangle2(p, at(to.positions[to.indices[t]]), at(to.positions[to.indices[t + 1]]),
                                                at(to.positions[to.indices[t + 2]])));
            }
          }
      if (best < std::numeric_limits<double>::max() && std::sqrt(best) <= static_cast<double>(ring) * cell) break;
    }
    distance[static_cast<size_t>(v)] = std::sqrt(best);
  });
  for (double d : distance) result.mean_mm += d, result.max_mm = std::max(result.max_mm, d);
  result.mean_mm /= static_cast<double>(distance.size());
  const auto p95 = distance.begin() + static_cast<std::ptrdiff_t>(0.95 * static_cast<double>(distance.size() - 1));
  std::nth_element(distance.begin(), p95, distance.end());
  result.p95_mm = *p95;
  return result;
}

SurfaceDistance symmetricDistance(const TriangleMesh& a, const TriangleMesh& b) {
  const SurfaceDistance ab = vertexToSurfaceDistance(a, b), ba = vertexToSurfaceDistance(b, a);
  return {(ab.mean_mm + ba.mean_mm) / 2, std::max(ab.p95_mm, ba.p95_mm), std::max(ab.max_mm, ba.max_mm)};
}

}  // namespace osteon::mesh
