#include "detail/CrossingSearch.h"

#include <deque>

#include <fcl/math/bv/OBB.h>
#include <fcl/narrowphase/detail/traversal/collision/intersect.h>

namespace osteon::collision {

CrossingSearch::CrossingSearch(const BoneHierarchy& a, const BoneHierarchy& b, const fcl::Transform3d& b_in_a)
    : a_(a), b_(b), rotation_(b_in_a.linear()), shift_(b_in_a.translation()) {}

CrossingSearch::CarriedBox CrossingSearch::carry(int node_b) const {
  const fcl::OBBd& box = b_.getBV(node_b).bv.obb;
  return {rotation_ * box.axis, rotation_ * box.To + shift_};
}

bool CrossingSearch::apart(int node_a, const CarriedBox& box_b, int node_b) const {
  // As fcl::overlap(R, T, OBB, OBB): b's box in the frame of a's box's axes.
  const fcl::OBBd& box_a = a_.getBV(node_a).bv.obb;
  const fcl::Matrix3d relative = box_a.axis.transpose() * box_b.axis;
  const fcl::Vector3d offset = (box_b.centre - box_a.To).transpose() * box_a.axis;
  return fcl::obbDisjoint(relative, offset, box_a.extent, b_.getBV(node_b).bv.obb.extent);
}

bool CrossingSearch::splitsA(int node_a, int node_b) const {
  const fcl::BVNode<fcl::OBBRSSd>& na = a_.getBV(node_a);
  const fcl::BVNode<fcl::OBBRSSd>& nb = b_.getBV(node_b);
  return nb.isLeaf() || (!na.isLeaf() && na.bv.size() > nb.bv.size());
}

void CrossingSearch::descend(int node_a, int node_b, const CarriedBox& box_b, CrossingList& found) const {
  if (apart(node_a, box_b, node_b)) return;
  const fcl::BVNode<fcl::OBBRSSd>& na = a_.getBV(node_a);
  const fcl::BVNode<fcl::OBBRSSd>& nb = b_.getBV(node_b);
  if (na.isLeaf() && nb.isLeaf()) {
    const fcl::Triangle& ta = a_.tri_indices[na.primitiveId()];
    const fcl::Triangle& tb = b_.tri_indices[nb.primitiveId()];
    if (fcl::detail::Intersect<double>::intersect_Triangle(a_.vertices[ta[0]], a_.vertices[ta[1]], a_.vertices[ta[2]],
                                                           b_.vertices[tb[0]], b_.vertices[tb[1]], b_.vertices[tb[2]],
                                                           rotation_, shift_))
      found.emplace_back(static_cast<uint32_t>(na.primitiveId()), static_cast<uint32_t>(nb.primitiveId()));
    return;
  }
  if (splitsA(node_a, node_b)) {
    descend(na.leftChild(), node_b, box_b, found);
    descend(na.rightChild(), node_b, box_b, found);
  } else {
    descend(node_a, nb.leftChild(), carry(nb.leftChild()), found);
    descend(node_a, nb.rightChild(), carry(nb.rightChild()), found);
  }
}

std::vector<std::pair<int, int>> CrossingSearch::parts(size_t parts) const {
  std::deque<std::pair<int, int>> open{{0, 0}};
  std::vector<std::pair<int, int>> leaves;
  while (!open.empty() && open.size() + leaves.size() < parts) {
    const auto [na, nb] = open.front();
    open.pop_front();
    if (apart(na, carry(nb), nb)) continue;
    if (a_.getBV(na).isLeaf() && b_.getBV(nb).isLeaf()) {
      leaves.emplace_back(na, nb);
    } else if (splitsA(na, nb)) {
      open.emplace_back(a_.getBV(na).leftChild(), nb);
      open.emplace_back(a_.getBV(na).rightChild(), nb);
    } else {
      open.emplace_back(na, b_.getBV(nb).leftChild());
      open.emplace_back(na, b_.getBV(nb).rightChild());
    }
  }
  leaves.insert(leaves.end(), open.begin(), open.end());
  return leaves;
}

void CrossingSearch::collect(int node_a, int node_b, CrossingList& found) const {
  descend(node_a, node_b, carry(node_b), found);
}

}  // namespace osteon::collision
