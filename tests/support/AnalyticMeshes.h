#pragma once
// Meshes whose geometry is known exactly, for proximity, picking and render tests.

#include <cmath>
#include <map>
#include <string>
#include <utility>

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

// A sphere of `radius` around `centre`: an icosahedron subdivided `levels` times
// (20 · 4^levels triangles), its vertices on the sphere, counter-clockwise seen
// from outside.
inline TriangleMesh sphereMesh(const std::string& name, double radius, int levels, const Vec3& centre = {0, 0, 0}) {
  const double g = (1 + std::sqrt(5.0)) / 2;
  std::vector<Vec3> v{{-1, g, 0},  {1, g, 0},  {-1, -g, 0}, {1, -g, 0}, {0, -1, g},  {0, 1, g},
                      {0, -1, -g}, {0, 1, -g}, {g, 0, -1},  {g, 0, 1},  {-g, 0, -1}, {-g, 0, 1}};
  std::vector<uint32_t> t{0, 11, 5,  0, 5,  1, 0, 1, 7, 0, 7,  10, 0, 10, 11, 1, 5, 9, 5, 11,
                          4, 11, 10, 2, 10, 7, 6, 7, 1, 8, 3,  9,  4, 3,  4,  2, 3, 2, 6, 3,
                          6, 8,  3,  8, 9,  4, 9, 5, 2, 4, 11, 6,  2, 10, 8,  6, 7, 9, 8, 1};
  for (Vec3& p : v) p = normalized(p);
  for (int level = 0; level < levels; ++level) {
    std::map<std::pair<uint32_t, uint32_t>, uint32_t> middle;
    auto middleOf = [&](uint32_t a, uint32_t b) {
      const auto key = std::minmax(a, b);
      auto [it, added] = middle.emplace(key, static_cast<uint32_t>(v.size()));
      if (added) v.push_back(normalized(v[a] + v[b]));
      return it->second;
    };
    std::vector<uint32_t> finer;
    for (size_t i = 0; i < t.size(); i += 3) {
      const uint32_t a = t[i], b = t[i + 1], c = t[i + 2];
      const uint32_t ab = middleOf(a, b), bc = middleOf(b, c), ca = middleOf(c, a);
      finer.insert(finer.end(), {a, ab, ca, b, bc, ab, c, ca, bc, ab, bc, ca});
    }
    t = std::move(finer);
  }
  TriangleMesh m;
  m.name = name;
  for (const Vec3& p : v) {
    const Vec3 q = centre + radius * p;
    m.positions.push_back({static_cast<float>(q[0]), static_cast<float>(q[1]), static_cast<float>(q[2])});
  }
  m.indices = std::move(t);
  return m;
}

}  // namespace osteon::test
