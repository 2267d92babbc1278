#pragma once
// An indexed triangle mesh in LPS millimetres: what meshing makes, smoothing and
// simplification change, and exporters and viewers take.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "common/LabelTable.h"

namespace osteon {

using Point3f = std::array<float, 3>;

struct TriangleMesh {
  std::string name;  // the bone's name
  Rgb color{1, 1, 1};
  std::vector<Point3f> positions;  // #V points, LPS mm
  std::vector<uint32_t> indices;   // #T × 3 vertex indices; counter-clockwise seen from outside

  size_t triangleCount() const { return indices.size() / 3; }
};

}  // namespace osteon
