#pragma once
// The six face neighbours of a voxel, the connectivity the bone-edge and
// thin-contact stages and the label editor step through.

#include <cstdint>

#include "common/Volume.h"

namespace osteon {

// Calls visit(q, axis) for each of the up to six face neighbours q of voxel v
// (linear offsets) inside the volume; axis 2 steps across slices.
template <class Visit>
void forEachFaceNeighbour(const VolumeGeometry& g, int64_t v, Visit&& visit) {
  const int64_t nx = g.size[0], ny = g.size[1], nz = g.size[2];
  const auto [x, y, z] = g.indexOf(v);
  if (x > 0) visit(v - 1, 0);
  if (x + 1 < nx) visit(v + 1, 0);
  if (y > 0) visit(v - nx, 1);
  if (y + 1 < ny) visit(v + nx, 1);
  if (z > 0) visit(v - nx * ny, 2);
  if (z + 1 < nz) visit(v + nx * ny, 2);
}

}  // namespace osteon
