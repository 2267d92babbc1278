#pragma once
// Every pair of crossing triangles of two bones (internal to the collision
// module: it speaks FCL's types). FCL's collision traversal, its box and triangle
// tests and its order of descent, written out so that a node of the second bone
// is carried into the first's frame once, not once for each box it is tested
// against, and so that one search can be cut into parts for several threads.

#include <cstdint>
#include <utility>
#include <vector>

#include "detail/TrackedFront.h"

namespace osteon::collision {

using CrossingList = std::vector<std::pair<uint32_t, uint32_t>>;  // (a's triangle, b's)

class CrossingSearch {
 public:
  // b placed in a's frame by `b_in_a`; both hierarchies must outlive the search.
  CrossingSearch(const BoneHierarchy& a, const BoneHierarchy& b, const fcl::Transform3d& b_in_a);

  // Node pairs (a's, b's) whose subtrees together hold every crossing, about
  // `parts` of them: the top of the descent, boxes apart dropped.
  std::vector<std::pair<int, int>> parts(size_t parts) const;

  // Appends the crossing triangle pairs under nodes (node_a, node_b).
  void collect(int node_a, int node_b, CrossingList& found) const;

 private:
  // A node of b, its box carried into a's frame.
  struct CarriedBox {
    fcl::Matrix3d axis;
    fcl::Vector3d centre;
  };
  CarriedBox carry(int node_b) const;
  bool apart(int node_a, const CarriedBox& box_b, int node_b) const;
  bool splitsA(int node_a, int node_b) const;  // FCL's rule: descend the larger, never a leaf
  void descend(int node_a, int node_b, const CarriedBox& box_b, CrossingList& found) const;

  const BoneHierarchy& a_;
  const BoneHierarchy& b_;
  fcl::Matrix3d rotation_;
  fcl::Vector3d shift_;
};

}  // namespace osteon::collision
