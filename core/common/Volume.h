#pragma once
// Volumes on a regular grid placed in LPS millimetres, as in ITK and DICOM:
//   lps = origin + direction * (spacing ⊙ index)

#include <algorithm>
#include <cstdint>
#include <vector>

#include "common/Vec3.h"

namespace osteon {

struct VolumeGeometry {
  Index3 size{0, 0, 0};         // voxels along i, j, k
  Vec3 spacing_mm{1, 1, 1};     // distance between voxel centres along i, j, k
  Vec3 origin_lps_mm{0, 0, 0};  // centre of voxel (0, 0, 0)
  Mat3 direction = kIdentity3;  // orthonormal; columns are the i, j, k axes in LPS

  int64_t voxelCount() const { return size[0] * size[1] * size[2]; }
  double voxelVolumeMm3() const { return spacing_mm[0] * spacing_mm[1] * spacing_mm[2]; }

  // Continuous voxel index → LPS mm.
  Vec3 indexToLps(const Vec3& index) const {
    const Vec3 scaled{index[0] * spacing_mm[0], index[1] * spacing_mm[1], index[2] * spacing_mm[2]};
    return origin_lps_mm + direction * scaled;
  }
  // LPS mm → continuous voxel index (the inverse of indexToLps).
  Vec3 lpsToIndex(const Vec3& lps) const {
    const Vec3 local = transposed(direction) * (lps - origin_lps_mm);
    return {local[0] / spacing_mm[0], local[1] / spacing_mm[1], local[2] / spacing_mm[2]};
  }
  bool contains(const Index3& v) const {
    return v[0] >= 0 && v[1] >= 0 && v[2] >= 0 && v[0] < size[0] && v[1] < size[1] && v[2] < size[2];
  }
  // Linear offset of voxel (i, j, k); i varies fastest.
  int64_t offset(int64_t i, int64_t j, int64_t k) const { return (k * size[1] + j) * size[0] + i; }
  // Voxel (i, j, k) of a linear offset: the inverse of offset().
  Index3 indexOf(int64_t offset) const {
    return {offset % size[0], (offset / size[0]) % size[1], offset / (size[0] * size[1])};
  }

  bool sameGrid(const VolumeGeometry& o, double tolerance_mm = 1e-4) const;
};

template <class T>
struct Volume {
  VolumeGeometry geometry;
  std::vector<T> voxels;  // geometry.voxelCount() values, i fastest, then j, then k

  Volume() = default;
  explicit Volume(const VolumeGeometry& g, T fill = T{})
      : geometry(g), voxels(static_cast<size_t>(g.voxelCount()), fill) {}

  T& at(int64_t i, int64_t j, int64_t k) { return voxels[static_cast<size_t>(geometry.offset(i, j, k))]; }
  const T& at(int64_t i, int64_t j, int64_t k) const { return voxels[static_cast<size_t>(geometry.offset(i, j, k))]; }
};

// CT intensities in Hounsfield units.
using CtVolume = Volume<int16_t>;
// Label values; 0 is background.
using LabelImage = Volume<uint8_t>;

Index3 nearestVoxel(const VolumeGeometry& geometry, const Vec3& lps_mm);

// The smallest box of voxel indices (inclusive) holding every voxel of `offsets`;
// lo > hi when there are none.
struct IndexBox {
  Index3 lo{INT64_MAX, INT64_MAX, INT64_MAX}, hi{-1, -1, -1};

  bool empty() const { return hi[0] < lo[0]; }
  void include(const Index3& voxel) {
    for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], voxel[a]), hi[a] = std::max(hi[a], voxel[a]);
  }
  bool contains(const Index3& voxel) const {
    for (int a = 0; a < 3; ++a)
      if (voxel[a] < lo[a] || voxel[a] > hi[a]) return false;
    return true;
  }
  // Voxels along each axis.
  Index3 extent() const { return {hi[0] - lo[0] + 1, hi[1] - lo[1] + 1, hi[2] - lo[2] + 1}; }
  // Grown by margin[a] voxels on both sides along each axis; it may then reach
  // beyond the volume (see clippedTo).
  IndexBox grownBy(const Index3& margin) const {
    IndexBox b;
    for (int a = 0; a < 3; ++a) b.lo[a] = lo[a] - margin[a], b.hi[a] = hi[a] + margin[a];
    return b;
  }
  IndexBox clippedTo(const VolumeGeometry& g) const {
    IndexBox b;
    for (int a = 0; a < 3; ++a) b.lo[a] = std::max<int64_t>(0, lo[a]), b.hi[a] = std::min(g.size[a] - 1, hi[a]);
    return b;
  }
};
IndexBox boundingBox(const VolumeGeometry& geometry, const std::vector<int64_t>& offsets);

}  // namespace osteon
