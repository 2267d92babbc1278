#include "detail/TrackedFront.h"

#include <algorithm>
#include <limits>

#include <fcl/math/bv/RSS.h>
#include <fcl/narrowphase/detail/primitive_shape_algorithm/triangle_distance.h>

namespace osteon::collision {
namespace {

// A fresh traversal after this many poses, or once the front has grown to more
// than twice (plus this many pairs) its fresh size: pairs looked at again only
// ever split, so the front grows, and the oldest poses' motion bounds loosen.
constexpr size_t kPosesBetweenFreshTraversals = 64;
constexpr size_t kFrontGrowthSlack = 1024;
// One query's descent: from a node pair and its lower bound down to the pairs
// that cannot hold triangles nearer than the nearest so far (appended to `front`).
class Traversal {
 public:
  using Entry = TrackedFront::Entry;

  Traversal(const BoneHierarchy& a, const BoneHierarchy& b, const fcl::Transform3d& b_in_a, uint32_t pose,
            std::vector<Entry>& front)
      : a_(a), b_(b), rotation_(b_in_a.linear()), shift_(b_in_a.translation()), pose_(pose), front_(front) {}

  // A node of b, its rectangle carried into a's frame (once for all the nodes
  // of a it is measured against).
  struct CarriedRectangle {
    fcl::Matrix3d axis;
    fcl::Vector3d corner;
  };
  CarriedRectangle carry(int node_b) const {
    const fcl::RSSd& rss = b_.getBV(node_b).bv.rss;
    return {rotation_ * rss.axis, rotation_ * rss.To + shift_};
  }

  // The two nodes' rectangle-swept-sphere distance (as fcl::distance(R, T, RSS,
  // RSS)), or two triangles' distance.
  double bound(int node_a, int node_b) { return bound(node_a, node_b, carry(node_b)); }
  double bound(int node_a, int node_b, const CarriedRectangle& carried) {
    const fcl::BVNode<fcl::OBBRSSd>& na = a_.getBV(node_a);
    const fcl::BVNode<fcl::OBBRSSd>& nb = b_.getBV(node_b);
    if (na.isLeaf() && nb.isLeaf()) return triangles(na.primitiveId(), nb.primitiveId());
    const fcl::RSSd &ra = na.bv.rss, &rb = nb.bv.rss;
    const fcl::Matrix3d relative = ra.axis.transpose() * carried.axis;
    const fcl::Vector3d offset = (carried.corner - ra.To).transpose() * ra.axis;
    const double d = fcl::rectDistance(relative, offset, ra.l, rb.l) - (ra.r + rb.r);
    return d < 0 ? 0 : d;
  }

  // Two triangles' distance; the nearest so far recorded.
  double triangles(int triangle_a, int triangle_b) {
    const fcl::Triangle& ta = a_.tri_indices[triangle_a];
    const fcl::Triangle& tb = b_.tri_indices[triangle_b];
    const fcl::Vector3d pa[3] = {a_.vertices[ta[0]], a_.vertices[ta[1]], a_.vertices[ta[2]]};
    const fcl::Vector3d pb[3] = {b_.vertices[tb[0]], b_.vertices[tb[1]], b_.vertices[tb[2]]};
    fcl::Vector3d p, q;
    const double d = fcl::detail::TriangleDistance<double>::triDistance(pa, pb, rotation_, shift_, p, q);
    if (d < best.distance_mm) best = {d, triangle_a, triangle_b, p, q};
    return d;
  }

  // Whether triangles at least this far apart can be passed over.
  bool rulesOut(double lower_bound) const { return lower_bound >= best.distance_mm; }

  void descend(int node_a, int node_b, double lower_bound) {
    const fcl::BVNode<fcl::OBBRSSd>& na = a_.getBV(node_a);
    const fcl::BVNode<fcl::OBBRSSd>& nb = b_.getBV(node_b);
    if (rulesOut(lower_bound) || (na.isLeaf() && nb.isLeaf())) {
      front_.push_back({node_a, node_b, lower_bound, pose_});
      return;
    }
    // Split the larger node (as FCL does), nearer child first.
    const bool split_a = !na.isLeaf() && (nb.isLeaf() || na.bv.size() > nb.bv.size());
    int first[2], second[2];
    if (split_a) {
      first[0] = na.leftChild(), first[1] = na.rightChild(), second[0] = second[1] = node_b;
    } else {
      first[0] = first[1] = node_a, second[0] = nb.leftChild(), second[1] = nb.rightChild();
    }
    double d0, d1;
    if (split_a) {
      const CarriedRectangle carried = carry(node_b);
      d0 = bound(first[0], node_b, carried), d1 = bound(first[1], node_b, carried);
    } else {
      d0 = bound(node_a, second[0]), d1 = bound(node_a, second[1]);
    }
    const int near = d1 < d0 ? 1 : 0;
    descend(first[near], second[near], near ? d1 : d0);
    descend(first[1 - near], second[1 - near], near ? d0 : d1);
  }

  // The entry's pairs again, when the motion since may have brought them within reach.
  void revisit(const Entry& e, double moved) {
    if (rulesOut(e.bound_mm - moved))
      front_.push_back(e);
    else
      descend(e.node_a, e.node_b, bound(e.node_a, e.node_b));
  }

  NearestTriangles best{std::numeric_limits<double>::max(), 0, 0, {}, {}};

 private:
  const BoneHierarchy& a_;
  const BoneHierarchy& b_;
  const fcl::Matrix3d rotation_;
  const fcl::Vector3d shift_;
  const uint32_t pose_;
  std::vector<Entry>& front_;
};

}  // namespace

std::vector<NodeSphere> nodeSpheresOf(const BoneHierarchy& bone) {
  std::vector<NodeSphere> spheres(static_cast<size_t>(bone.getNumBVs()));
  // Children come after their parent in FCL's node order: from the last node
  // back, each parent's sphere holds its children's.
  for (int i = bone.getNumBVs() - 1; i >= 0; --i) {
    const fcl::BVNode<fcl::OBBRSSd>& node = bone.getBV(i);
    NodeSphere& s = spheres[static_cast<size_t>(i)];
    s.centre = node.bv.obb.To;
    if (node.isLeaf()) {
      const fcl::Triangle& t = bone.tri_indices[node.primitiveId()];
      for (int v = 0; v < 3; ++v) s.radius = std::max(s.radius, (bone.vertices[t[v]] - s.centre).norm());
    } else {
      for (int c : {node.leftChild(), node.rightChild()}) {
        const NodeSphere& child = spheres[static_cast<size_t>(c)];
        s.radius = std::max(s.radius, (child.centre - s.centre).norm() + child.radius);
      }
    }
  }
  return spheres;
}

bool TrackedFront::beginQuery(const fcl::Transform3d& b_in_a) {
  const bool fresh = front_.empty() || poses_.size() >= kPosesBetweenFreshTraversals ||
                     front_.size() > 2 * fresh_size_ + kFrontGrowthSlack;
  if (fresh) poses_.clear();
  poses_.push_back(b_in_a);
  // A point x of b, in a's frame, has moved since pose k by
  // |ΔR·x + Δt| ≤ |ΔR·c + Δt| + ‖ΔR‖·r over a node's sphere (c, r).
  since_.resize(poses_.size());
  for (size_t k = 0; k < poses_.size(); ++k) {
    since_[k].turn = b_in_a.linear() - poses_[k].linear();
    since_[k].shift = b_in_a.translation() - poses_[k].translation();
    since_[k].turn_norm = since_[k].turn.norm();
  }
  return fresh;
}

double TrackedFront::movedSince(const Entry& e, const NodeSphere& b_node) const {
  const Motion& m = since_[e.pose];
  return (m.turn * b_node.centre + m.shift).norm() + m.turn_norm * b_node.radius;
}

NearestTriangles NearestFront::query(const BoneHierarchy& a, const BoneHierarchy& b,
                                     const std::vector<NodeSphere>& spheres_b, const fcl::Transform3d& b_in_a) {
  const bool fresh = beginQuery(b_in_a);
  std::vector<Entry>& next = spare_;  // kept, so that no query allocates (or faults in) a new front
  next.clear();
  Traversal traversal(a, b, b_in_a, currentPose(), next);
  traversal.triangles(last_a_, last_b_);
  if (fresh) {
    traversal.descend(0, 0, traversal.bound(0, 0));
    fresh_size_ = next.size();
  } else {
    // The best only falls as the sweep goes on: a pair kept against it stays ruled out.
    for (const Entry& e : front_) traversal.revisit(e, movedSince(e, spheres_b[static_cast<size_t>(e.node_b)]));
  }
  front_.swap(next);
  last_a_ = traversal.best.triangle_a;
  last_b_ = traversal.best.triangle_b;
  return traversal.best;
}

}  // namespace osteon::collision
