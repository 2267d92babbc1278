#pragma once
// A closed mesh's signed distance field on a regular grid in the mesh's own frame:
// how far a point lies from the surface, negative inside. Built once per bone; the
// penetration depth and overlap volume of two bones are read from it.

#include <array>
#include <cstdint>
#include <vector>

#include "common/Vec3.h"

namespace osteon::collision {

using Triangle = std::array<uint32_t, 3>;

class SignedDistanceField {
 public:
  // About `target_nodes` grid nodes over the mesh's box plus a margin of two
  // spacings (the spacing follows from the box). Distances are exact to the
  // nearest triangle within one spacing of the surface and, farther out, to the
  // nearest triangle of the nearest node there (Felzenszwalb and Huttenlocher's
  // distance transform, carrying that node); the sign is the parity of crossings
  // along +x. The mesh must be closed.
  static SignedDistanceField fromMesh(const std::vector<Vec3>& vertices, const std::vector<Triangle>& triangles,
                                      int64_t target_nodes = int64_t{1} << 20);

  // The distance at p (mm, the mesh's frame), trilinear between the nodes; beyond
  // the grid a positive value at least the margin.
  double at(const Vec3& p) const;

  double spacingMm() const { return spacing_; }
  const Index3& size() const { return size_; }

 private:
  Vec3 origin_{0, 0, 0};  // node (0, 0, 0)
  double spacing_ = 1;
  Index3 size_{0, 0, 0};
  std::vector<float> values_;  // x fastest

  double node(int64_t i, int64_t j, int64_t k) const {
    return values_[static_cast<size_t>((k * size_[1] + j) * size_[0] + i)];
  }
};

// The closest point to p on triangle (a, b, c) (Ericson, Real-Time Collision
// Detection, 5.1.5).
Vec3 closestPointOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);

}  // namespace osteon::collision
