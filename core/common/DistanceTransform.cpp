#include "common/DistanceTransform.h"

#include <limits>

#include "common/Parallel.h"

namespace osteon {
namespace {

constexpr float kInfinity = std::numeric_limits<float>::infinity();

// One line: f[n] (squared distances so far, +inf where unknown) becomes
// min over m of f[m] + (spacing·(n − m))². `v` and `z` are scratch of size n and n+1.
void transformLine(float* f, int64_t count, int64_t stride, double spacing, std::vector<float>& line,
                   std::vector<int64_t>& v, std::vector<double>& z) {
  line.resize(static_cast<size_t>(count));
  v.resize(static_cast<size_t>(count));
  z.resize(static_cast<size_t>(count + 1));
  for (int64_t n = 0; n < count; ++n) line[static_cast<size_t>(n)] = f[n * stride];
  const double s2 = spacing * spacing;
  int64_t hull = -1;
  for (int64_t q = 0; q < count; ++q) {
    if (line[static_cast<size_t>(q)] == kInfinity) continue;
    double cut = -std::numeric_limits<double>::infinity();
    while (hull >= 0) {
      const int64_t p = v[static_cast<size_t>(hull)];
      cut = ((line[static_cast<size_t>(q)] + s2 * q * q) - (line[static_cast<size_t>(p)] + s2 * p * p)) /
            (2.0 * s2 * static_cast<double>(q - p));
      if (cut > z[static_cast<size_t>(hull)]) break;
      --hull;
    }
    ++hull;
    v[static_cast<size_t>(hull)] = q;
    z[static_cast<size_t>(hull)] = hull == 0 ? -std::numeric_limits<double>::infinity() : cut;
    z[static_cast<size_t>(hull + 1)] = std::numeric_limits<double>::infinity();
  }
  if (hull < 0) return;  // nothing known on this line yet
  int64_t k = 0;
  for (int64_t q = 0; q < count; ++q) {
    while (z[static_cast<size_t>(k + 1)] < static_cast<double>(q)) ++k;
    const int64_t p = v[static_cast<size_t>(k)];
    const double d = static_cast<double>(q - p);
    f[q * stride] = static_cast<float>(line[static_cast<size_t>(p)] + s2 * d * d);
  }
}

}  // namespace

std::vector<float> squaredDistanceToOutside(const Volume<uint8_t>& inside) {
  const VolumeGeometry& g = inside.geometry;
  const int64_t nx = g.size[0], ny = g.size[1], nz = g.size[2];
  std::vector<float> d(inside.voxels.size());
  for (size_t n = 0; n < d.size(); ++n) d[n] = inside.voxels[n] ? kInfinity : 0.0f;
  // x lines, then y, then z; each pass over independent lines runs in parallel.
  parallelFor(0, nz, [&](int64_t k) {
    std::vector<float> line;
    std::vector<int64_t> v;
    std::vector<double> z;
    for (int64_t j = 0; j < ny; ++j)
      transformLine(&d[static_cast<size_t>(g.offset(0, j, k))], nx, 1, g.spacing_mm[0], line, v, z);
    for (int64_t i = 0; i < nx; ++i)
      transformLine(&d[static_cast<size_t>(g.offset(i, 0, k))], ny, nx, g.spacing_mm[1], line, v, z);
  });
  parallelFor(0, ny, [&](int64_t j) {
    std::vector<float> line;
    std::vector<int64_t> v;
    std::vector<double> z;
    for (int64_t i = 0; i < nx; ++i)
      transformLine(&d[static_cast<size_t>(g.offset(i, j, 0))], nz, nx * ny, g.spacing_mm[2], line, v, z);
  });
  return d;
}

}  // namespace osteon
