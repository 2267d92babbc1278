#pragma once
// The peer the proximity benches measure Osteon's engine against: FCL as a
// competent user would write it. One collision object per bone in FCL's dynamic
// AABB tree; per update the moved bones' transforms, the tree updated, then
// fcl::distance (with nearest points) for each pair with a moved bone, and
// fcl::collide (every crossing triangle pair) for the pairs whose boxes the tree
// finds touching.

#include <memory>
#include <vector>

#include "common/Pose.h"
#include "common/TriangleMesh.h"

namespace osteon::collision {

class FclProximityPeer {
 public:
  explicit FclProximityPeer(const std::vector<TriangleMesh>& bones);
  ~FclProximityPeer();

  void setPose(size_t bone, const Pose& pose);

  struct Result {
    std::vector<double> distance_mm;  // per pair (a, b), a < b, in order; 0 where they touch
    std::vector<bool> colliding;      // per pair: fcl::collide found crossing triangles
    size_t crossing_pairs = 0;        // triangle pairs, over all bone pairs
  };
  // The result for the poses set; pairs with no moved bone keep their last figures.
  const Result& query();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace osteon::collision
