#pragma once
// Meshes whose geometry is known exactly, for proximity, picking and render tests.

#include <string>

#include "common/TriangleMesh.h"
#include "common/Vec3.h"

namespace osteon::test {

// An axis-aligned cube of half-size h around `centre`: 8 vertices, 12 triangles,
// counter-clockwise seen from outside.
inline TriangleMesh cubeMesh(const std::string& name, float h, const Vec3& centre = {0, 0, 0}) {
  TriangleMesh m;
  m.name = name;
  for (int c = 0; c < 8; ++c)
    m.positions.push_back({static_cast<float>(centre[0]) + (c & 1 ? h : -h),
                           static_cast<float>(centre[1]) + (c & 2 ? h : -h),
                           static_cast<float>(centre[2]) + (c & 4 ? h : -h)});
  m.indices = {0, 2, 1, 1, 2, 3, 4, 5, 6, 5, 7, 6, 0, 1, 4, 1, 5, 4,
               2, 6, 3, 3, 6, 7, 0, 4, 2, 2, 4, 6, 1, 3, 5, 3, 7, 5};
  return m;
}

}  // namespace osteon::test
