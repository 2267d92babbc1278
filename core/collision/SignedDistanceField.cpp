#include "collision/SignedDistanceField.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace osteon::collision {
namespace {

constexpr double kFar = std::numeric_limits<double>::infinity();

// Felzenszwalb and Huttenlocher's 1D lower envelope of parabolas along one grid
// line (n samples `stride` apart, `spacing` mm): f becomes the least squared
// distance to a seed plus its own f, feature the seed it came from.
class LineTransform {
 public:
  void run(double* f, int64_t* feature, int64_t first, int64_t stride, int64_t n, double spacing) {
    in_f_.resize(static_cast<size_t>(n));
    in_feature_.resize(static_cast<size_t>(n));
    apex_.resize(static_cast<size_t>(n));
    bound_.resize(static_cast<size_t>(n) + 1);
    for (int64_t q = 0; q < n; ++q) {
      in_f_[static_cast<size_t>(q)] = f[first + q * stride];
      in_feature_[static_cast<size_t>(q)] = feature[first + q * stride];
    }
    int64_t k = -1;
    for (int64_t q = 0; q < n; ++q) {
      const double fq = in_f_[static_cast<size_t>(q)];
      if (fq == kFar) continue;
      const double xq = static_cast<double>(q) * spacing;
      double s = -kFar;
      while (k >= 0) {
        const int64_t v = apex_[static_cast<size_t>(k)];
        const double xv = static_cast<double>(v) * spacing;
        s = ((fq + xq * xq) - (in_f_[static_cast<size_t>(v)] + xv * xv)) / (2 * (xq - xv));
        if (s > bound_[static_cast<size_t>(k)]) break;
        --k;
      }
      ++k;
      apex_[static_cast<size_t>(k)] = q;
      bound_[static_cast<size_t>(k)] = k == 0 ? -kFar : s;
      bound_[static_cast<size_t>(k) + 1] = kFar;
    }
    if (k < 0) return;  // no seed on this line: it stays unreached
    k = 0;
    for (int64_t q = 0; q < n; ++q) {
      const double xq = static_cast<double>(q) * spacing;
      while (bound_[static_cast<size_t>(k) + 1] < xq) ++k;
      const int64_t v = apex_[static_cast<size_t>(k)];
      const double dx = xq - static_cast<double>(v) * spacing;
      f[first + q * stride] = dx * dx + in_f_[static_cast<size_t>(v)];
      feature[first + q * stride] = in_feature_[static_cast<size_t>(v)];
    }
  }

 private:
  std::vector<double> in_f_;
  std::vector<int64_t> in_feature_, apex_;
  std::vector<double> bound_;
};

}  // namespace

Vec3 closestPointOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Vec3 bp = p - b;
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + (d1 / (d1 - d3)) * ab;
  const Vec3 cp = p - c;
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + (d2 / (d2 - d6)) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0) return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
  const double sum = va + vb + vc;
  if (!(sum > 0)) return a;  // a degenerate triangle: its regions above already held p
  return a + (vb / sum) * ab + (vc / sum) * ac;
}

SignedDistanceField SignedDistanceField::fromMesh(const std::vector<Vec3>& vertices,
                                                  const std::vector<Triangle>& triangles, int64_t target_nodes) {
  SignedDistanceField field;
  if (vertices.empty() || triangles.empty()) return field;
  Vec3 low = vertices[0], high = vertices[0];
  for (const Vec3& v : vertices)
    for (int d = 0; d < 3; ++d) {
      low[d] = std::min(low[d], v[d]);
      high[d] = std::max(high[d], v[d]);
    }
  const Vec3 extent = high - low;
  const double target = static_cast<double>(std::max<int64_t>(target_nodes, 64));
  const double floor_mm = std::max({extent[0], extent[1], extent[2], 1e-6}) * 1e-3;
  double h =
      std::cbrt(std::max(extent[0], floor_mm) * std::max(extent[1], floor_mm) * std::max(extent[2], floor_mm) / target);
  for (int pass = 0; pass < 4; ++pass)  // the margin of two spacings counts too
    h = std::cbrt((extent[0] + 4 * h) * (extent[1] + 4 * h) * (extent[2] + 4 * h) / target);
  field.spacing_ = h;
  for (int d = 0; d < 3; ++d) {
    field.origin_[d] = low[d] - 2 * h;
    field.size_[d] = static_cast<int64_t>(std::ceil((extent[d] + 4 * h) / h)) + 1;
  }
  const int64_t nx = field.size_[0], ny = field.size_[1], nz = field.size_[2];
  const auto count = static_cast<size_t>(nx * ny * nz);
  auto nodeAt = [&](int64_t i, int64_t j, int64_t k) {
    return Vec3{field.origin_[0] + static_cast<double>(i) * h, field.origin_[1] + static_cast<double>(j) * h,
                field.origin_[2] + static_cast<double>(k) * h};
  };
  auto nodeRange = [&](double lo, double hi, int d, int64_t n) {
    const auto first = static_cast<int64_t>(std::floor((lo - field.origin_[d]) / h)) - 1;
    const auto last = static_cast<int64_t>(std::ceil((hi - field.origin_[d]) / h)) + 1;
    return std::pair<int64_t, int64_t>{std::max<int64_t>(first, 0), std::min<int64_t>(last, n - 1)};
  };

  // 1. Exact distances within a spacing of every triangle.
  std::vector<double> squared(count, kFar);
  std::vector<int64_t> nearest_triangle(count, -1);
  for (size_t t = 0; t < triangles.size(); ++t) {
    const Vec3 &a = vertices[triangles[t][0]], &b = vertices[triangles[t][1]], &c = vertices[triangles[t][2]];
    std::pair<int64_t, int64_t> range[3];
    for (int d = 0; d < 3; ++d)
      range[d] = nodeRange(std::min({a[d], b[d], c[d]}), std::max({a[d], b[d], c[d]}), d, field.size_[d]);
    for (int64_t k = range[2].first; k <= range[2].second; ++k)
      for (int64_t j = range[1].first; j <= range[1].second; ++j)
        for (int64_t i = range[0].first; i <= range[0].second; ++i) {
          const Vec3 p = nodeAt(i, j, k);
          const Vec3 q = closestPointOnTriangle(p, a, b, c) - p;
          const double d2 = dot(q, q);
          const auto n = static_cast<size_t>((k * ny + j) * nx + i);
          if (d2 < squared[n]) {
            squared[n] = d2;
            nearest_triangle[n] = static_cast<int64_t>(t);
          }
        }
  }

  // 2. Farther out: the nearest triangle of the nearest node reached in step 1.
  std::vector<double> f(count, kFar);
  std::vector<int64_t> seed(count, -1);
  for (size_t n = 0; n < count; ++n)
    if (nearest_triangle[n] >= 0) {
      f[n] = 0;
      seed[n] = static_cast<int64_t>(n);
    }
  LineTransform line;
  for (int64_t k = 0; k < nz; ++k)
    for (int64_t j = 0; j < ny; ++j) line.run(f.data(), seed.data(), (k * ny + j) * nx, 1, nx, h);
  for (int64_t k = 0; k < nz; ++k)
    for (int64_t i = 0; i < nx; ++i) line.run(f.data(), seed.data(), k * ny * nx + i, nx, ny, h);
  for (int64_t j = 0; j < ny; ++j)
    for (int64_t i = 0; i < nx; ++i) line.run(f.data(), seed.data(), j * nx + i, nx * ny, nz, h);

  std::vector<int64_t> triangle_of(count, -1);
  std::vector<double> distance(count, kFar);
  auto distanceTo = [&](int64_t t, const Vec3& p) {
    const Triangle& tri = triangles[static_cast<size_t>(t)];
    return norm(closestPointOnTriangle(p, vertices[tri[0]], vertices[tri[1]], vertices[tri[2]]) - p);
  };
  for (int64_t k = 0; k < nz; ++k)
    for (int64_t j = 0; j < ny; ++j)
      for (int64_t i = 0; i < nx; ++i) {
        const auto n = static_cast<size_t>((k * ny + j) * nx + i);
        if (nearest_triangle[n] >= 0) {
          triangle_of[n] = nearest_triangle[n];
          distance[n] = std::sqrt(squared[n]);
        } else if (seed[n] >= 0) {
          triangle_of[n] = nearest_triangle[static_cast<size_t>(seed[n])];
          distance[n] = distanceTo(triangle_of[n], nodeAt(i, j, k));
        }
      }

  // 3. The nearest node of step 1 can lie a few spacings to the side of the
  // nearest point (its band is jagged), which overestimated distances 6 mm deep in
  // a sphere by 0.1–0.2 mm: two sweeps, forwards and backwards along every axis,
  // try the triangles of the neighbours already swept (Bridson's SDFGen does
  // eight; after step 2 two reach the analytic tests' 0.02 mm at a quarter of
  // the time).
  for (const int64_t step : {1, -1}) {
    const int64_t di = step, dj = step, dk = step;
    for (int64_t kk = 0; kk < nz; ++kk)
      for (int64_t jj = 0; jj < ny; ++jj)
        for (int64_t ii = 0; ii < nx; ++ii) {
          const int64_t i = di > 0 ? ii : nx - 1 - ii, j = dj > 0 ? jj : ny - 1 - jj, k = dk > 0 ? kk : nz - 1 - kk;
          const auto n = static_cast<size_t>((k * ny + j) * nx + i);
          const Vec3 p = nodeAt(i, j, k);
          for (int m = 1; m < 8; ++m) {
            const int64_t si = i - (m & 1 ? di : 0), sj = j - (m & 2 ? dj : 0), sk = k - (m & 4 ? dk : 0);
            if (si < 0 || si >= nx || sj < 0 || sj >= ny || sk < 0 || sk >= nz) continue;
            const int64_t t = triangle_of[static_cast<size_t>((sk * ny + sj) * nx + si)];
            if (t < 0 || t == triangle_of[n]) continue;
            const double d = distanceTo(t, p);
            if (d < distance[n]) distance[n] = d, triangle_of[n] = t;
          }
        }
  }
  field.values_.resize(count);
  for (size_t n = 0; n < count; ++n) field.values_[n] = static_cast<float>(distance[n]);

  // 4. Inside where a ray along +x crosses the surface an odd number of times. The
  // rays pass a hair off the nodes' rows, so that none runs exactly through an
  // edge or vertex of the mesh (marching-cubes vertices lie on grid lines).
  const double off_y = 0.7071e-5 * h, off_z = 0.5773e-5 * h;
  std::vector<std::vector<double>> crossings(static_cast<size_t>(ny * nz));
  for (const Triangle& t : triangles) {
    const Vec3 &a = vertices[t[0]], &b = vertices[t[1]], &c = vertices[t[2]];
    const double det = (b[1] - a[1]) * (c[2] - a[2]) - (c[1] - a[1]) * (b[2] - a[2]);
    if (det == 0) continue;  // edge-on to the rays
    const auto [j0, j1] = nodeRange(std::min({a[1], b[1], c[1]}), std::max({a[1], b[1], c[1]}), 1, ny);
    const auto [k0, k1] = nodeRange(std::min({a[2], b[2], c[2]}), std::max({a[2], b[2], c[2]}), 2, nz);
    for (int64_t k = k0; k <= k1; ++k)
      for (int64_t j = j0; j <= j1; ++j) {
        const double y = field.origin_[1] + static_cast<double>(j) * h + off_y;
        const double z = field.origin_[2] + static_cast<double>(k) * h + off_z;
        const double u = ((y - a[1]) * (c[2] - a[2]) - (c[1] - a[1]) * (z - a[2])) / det;
        const double w = ((b[1] - a[1]) * (z - a[2]) - (y - a[1]) * (b[2] - a[2])) / det;
        if (u < 0 || w < 0 || u + w > 1) continue;
        crossings[static_cast<size_t>(k * ny + j)].push_back(a[0] + u * (b[0] - a[0]) + w * (c[0] - a[0]));
      }
  }
  for (int64_t k = 0; k < nz; ++k)
    for (int64_t j = 0; j < ny; ++j) {
      std::vector<double>& xs = crossings[static_cast<size_t>(k * ny + j)];
      std::sort(xs.begin(), xs.end());
      size_t passed = 0;
      for (int64_t i = 0; i < nx; ++i) {
        const double x = field.origin_[0] + static_cast<double>(i) * h;
        while (passed < xs.size() && xs[passed] < x) ++passed;
        if (passed % 2 == 1) field.values_[static_cast<size_t>((k * ny + j) * nx + i)] *= -1;
      }
    }
  return field;
}

double SignedDistanceField::at(const Vec3& p) const {
  if (values_.empty()) return kFar;
  double u[3], outside = 0;
  for (int d = 0; d < 3; ++d) {
    u[d] = (p[d] - origin_[d]) / spacing_;
    const double last = static_cast<double>(size_[d] - 1);
    const double beyond = u[d] < 0 ? -u[d] : u[d] > last ? u[d] - last : 0;
    outside += beyond * beyond;
  }
  if (outside > 0) return 2 * spacing_ + std::sqrt(outside) * spacing_;
  int64_t i[3];
  double t[3];
  for (int d = 0; d < 3; ++d) {
    i[d] = std::min(static_cast<int64_t>(u[d]), size_[d] - 2);
    t[d] = u[d] - static_cast<double>(i[d]);
  }
  auto along_x = [&](int64_t j, int64_t k) { return (1 - t[0]) * node(i[0], j, k) + t[0] * node(i[0] + 1, j, k); };
  const double low = (1 - t[1]) * along_x(i[1], i[2]) + t[1] * along_x(i[1] + 1, i[2]);
  const double high = (1 - t[1]) * along_x(i[1], i[2] + 1) + t[1] * along_x(i[1] + 1, i[2] + 1);
  return (1 - t[2]) * low + t[2] * high;
}

}  // namespace osteon::collision
