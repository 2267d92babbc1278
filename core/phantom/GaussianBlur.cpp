#include "phantom/GaussianBlur.h"

#include <algorithm>
#include <cmath>

#include "common/Parallel.h"

namespace osteon::phantom {
namespace {

std::vector<float> kernel(double sigma_voxels) {
  const int radius = std::max(1, static_cast<int>(std::ceil(3.0 * sigma_voxels)));
  std::vector<float> k(2 * radius + 1);
  double sum = 0;
  for (int i = -radius; i <= radius; ++i)
    sum += k[i + radius] = static_cast<float>(std::exp(-0.5 * i * i / (sigma_voxels * sigma_voxels)));
  for (float& v : k) v = static_cast<float>(v / sum);
  return k;
}

// Convolves every line of voxels along `axis` with `k`.
void blurAxis(std::vector<float>& values, const Index3& size, int axis, const std::vector<float>& k) {
  const int radius = static_cast<int>(k.size() / 2);
  const int64_t stride = axis == 0 ? 1 : axis == 1 ? size[0] : size[0] * size[1];
  const int64_t length = size[axis];
  // The lines along `axis` are indexed by the other two axes.
  const int a1 = axis == 0 ? 1 : 0, a2 = axis == 2 ? 1 : 2;
  const int64_t stride1 = a1 == 0 ? 1 : a1 == 1 ? size[0] : size[0] * size[1];
  const int64_t stride2 = a2 == 0 ? 1 : a2 == 1 ? size[0] : size[0] * size[1];
  parallelFor(0, size[a2], [&](int64_t i2) {
    std::vector<float> line(static_cast<size_t>(length));
    for (int64_t i1 = 0; i1 < size[a1]; ++i1) {
      float* base = values.data() + i1 * stride1 + i2 * stride2;
      for (int64_t t = 0; t < length; ++t) line[t] = base[t * stride];
      for (int64_t t = 0; t < length; ++t) {
        float acc = 0;
        for (int o = -radius; o <= radius; ++o) acc += k[o + radius] * line[std::clamp<int64_t>(t + o, 0, length - 1)];
        base[t * stride] = acc;
      }
    }
  });
}

}  // namespace

void gaussianBlur(std::vector<float>& values, const VolumeGeometry& geometry, double sigma_mm) {
  if (sigma_mm <= 0) return;
  for (int axis = 0; axis < 3; ++axis) {
    const double sigma_voxels = sigma_mm / geometry.spacing_mm[axis];
    if (sigma_voxels < 0.2 || geometry.size[axis] < 2) continue;  // narrower than a voxel: no effect
    blurAxis(values, geometry.size, axis, kernel(sigma_voxels));
  }
}

}  // namespace osteon::phantom
