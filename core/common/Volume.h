#pragma once
// Volumes on a regular grid placed in LPS millimetres, as in ITK and DICOM:
//   lps = origin + direction * (spacing ⊙ index)

#include <cstdint>
#include <vector>

#include "common/Vec3.h"

namespace osteon {

struct VolumeGeometry {
  Index3 size{0, 0, 0};          // voxels along i, j, k
  Vec3 spacing_mm{1, 1, 1};      // distance between voxel centres along i, j, k
  Vec3 origin_lps_mm{0, 0, 0};   // centre of voxel (0, 0, 0)
  Mat3 direction = kIdentity3;   // orthonormal; columns are the i, j, k axes in LPS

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
  const T& at(int64_t i, int64_t j, int64_t k) const {
    return voxels[static_cast<size_t>(geometry.offset(i, j, k))];
  }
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
};
IndexBox boundingBox(const VolumeGeometry& geometry, const std::vector<int64_t>& offsets);

}  // namespace osteon
