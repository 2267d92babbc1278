#include "common/DistanceTransform.h"

#include <algorithm>
#include <limits>

#include "common/Parallel.h"

namespace osteon {
namespace {

constexpr float kInfinity = std::numeric_limits<float>::infinity();

struct LineScratch {
  std::vector<float> line;
  std::vector<int64_t> v;
  std::vector<double> z;
};

// One line: f[n] (squared distances so far, +inf where unknown) becomes
// min over m of f[m] + (spacing·(n − m))². With border_is_outside, the positions
// just beyond both ends count as distance 0 too.
void transformLine(float* f, int64_t count, int64_t stride, double spacing, bool border_is_outside, LineScratch& s) {
  std::vector<float>& line = s.line;
  std::vector<int64_t>& v = s.v;
  std::vector<double>& z = s.z;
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
  if (hull >= 0) {
    int64_t k = 0;
    for (int64_t q = 0; q < count; ++q) {
      while (z[static_cast<size_t>(k + 1)] < static_cast<double>(q)) ++k;
      const int64_t p = v[static_cast<size_t>(k)];
      const double d = static_cast<double>(q - p);
      f[q * stride] = static_cast<float>(line[static_cast<size_t>(p)] + s2 * d * d);
    }
  }
  if (border_is_outside)
    for (int64_t q = 0; q < count; ++q) {
      const double to_border = static_cast<double>(std::min(q + 1, count - q));
      f[q * stride] = std::min(f[q * stride], static_cast<float>(s2 * to_border * to_border));
    }
}

// Both in-plane passes over one slice of width × height values, row-major.
void transformSlice(float* d, int64_t width, int64_t height, double spacing_x, double spacing_y, bool border_is_outside,
                    LineScratch& scratch) {
  for (int64_t j = 0; j < height; ++j) transformLine(d + j * width, width, 1, spacing_x, border_is_outside, scratch);
  for (int64_t i = 0; i < width; ++i) transformLine(d + i, height, width, spacing_y, border_is_outside, scratch);
}

}  // namespace

std::vector<float> squaredDistanceToOutside(const Volume<uint8_t>& inside) {
  const VolumeGeometry& g = inside.geometry;
  const int64_t nx = g.size[0], ny = g.size[1], nz = g.size[2];
  std::vector<float> d(inside.voxels.size());
  for (size_t n = 0; n < d.size(); ++n) d[n] = inside.voxels[n] ? kInfinity : 0.0f;
  // x and y lines slice by slice, then z lines; each pass runs in parallel.
  parallelFor(0, nz, [&](int64_t k) {
    LineScratch scratch;
    transformSlice(&d[static_cast<size_t>(g.offset(0, 0, k))], nx, ny, g.spacing_mm[0], g.spacing_mm[1], false,
                   scratch);
  });
  parallelFor(0, ny, [&](int64_t j) {
    LineScratch scratch;
    for (int64_t i = 0; i < nx; ++i)
      transformLine(&d[static_cast<size_t>(g.offset(i, j, 0))], nz, nx * ny, g.spacing_mm[2], false, scratch);
  });
  return d;
}

std::vector<float> squaredDistanceInSlice(const uint8_t* inside, int64_t width, int64_t height, double spacing_x,
                                          double spacing_y) {
  std::vector<float> d(static_cast<size_t>(width * height));
  for (size_t n = 0; n < d.size(); ++n) d[n] = inside[n] ? kInfinity : 0.0f;
  LineScratch scratch;
  transformSlice(d.data(), width, height, spacing_x, spacing_y, true, scratch);
  return d;
}

std::vector<float> squaredDepthInRegion(const VolumeGeometry& g, const std::vector<int64_t>& region) {
  if (region.empty()) return {};
  Index3 lo{g.size[0], g.size[1], g.size[2]}, hi{-1, -1, -1};
  for (int64_t v : region) {
    const Index3 at = g.indexOf(v);
    for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], at[a]), hi[a] = std::max(hi[a], at[a]);
  }
  VolumeGeometry box = g;
  for (int a = 0; a < 3; ++a) box.size[a] = hi[a] - lo[a] + 3;
  auto boxOffset = [&](int64_t v) {
    const Index3 at = g.indexOf(v);
    return box.offset(at[0] - lo[0] + 1, at[1] - lo[1] + 1, at[2] - lo[2] + 1);
  };
  Volume<uint8_t> inside(box, 0);
  for (int64_t v : region) inside.voxels[static_cast<size_t>(boxOffset(v))] = 1;
  const std::vector<float> depth2 = squaredDistanceToOutside(inside);
  std::vector<float> out(region.size());
  for (size_t n = 0; n < region.size(); ++n) out[n] = depth2[static_cast<size_t>(boxOffset(region[n]))];
  return out;
}

}  // namespace osteon
