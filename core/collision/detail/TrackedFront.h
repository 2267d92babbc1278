#pragma once
// Two bones' nearest triangles, kept from query to query (internal to the
// collision module: it speaks FCL's types).
//
// A fresh traversal of the two bounding-volume hierarchies descends wherever a
// pair of nodes could hold triangles nearer than the nearest pair so far, and stops at a set of node pairs that
// together cover every pair of triangles: its front. Each front pair keeps the lower bound on its triangles' distance
// it was stopped at, and the pose it was taken in. The next query, after a small motion, lowers each bound by how far
// the motion can have carried the second node's triangles (its bounding sphere, moved from that pose to this one) and
// looks again only at the pairs that could now be nearer than the nearest pair; the rest stay as they are. The result
// is the exact minimum a fresh traversal finds, after a small motion at about 60 % of its tests (the idea of Ehmann and
// Lin's generalized front tracking, with per-node motion bounds). Tried for the crossing search too, and not kept:
// there nearly every front pair lies within a frame's motion of touching, so nearly all are looked at again, each at a
// higher cost than FCL's box-overlap test.

#include <cstdint>
#include <utility>
#include <vector>

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/math/bv/OBBRSS.h>

namespace osteon::collision {

using BoneHierarchy = fcl::BVHModel<fcl::OBBRSSd>;

// A sphere about a hierarchy node's box centre that holds all its triangles, in
// the bone's own frame (mm): one per node, in the hierarchy's node order.
struct NodeSphere {
  fcl::Vector3d centre;
  double radius = 0;
};
std::vector<NodeSphere> nodeSpheresOf(const BoneHierarchy& bone);

// The node pairs where the last traversal of one pair of bones stopped.
class TrackedFront {
 public:
  struct Entry {
    int node_a, node_b;
    double bound_mm;  // none of their triangles were nearer each other, in pose `pose`
    uint32_t pose;    // index into poses_
  };
  size_t size() const { return front_.size(); }

 protected:
  // Records the pose (b in a's frame) a query starts from; true when the query
  // must traverse afresh (the first, or the front grown or its poses too many).
  bool beginQuery(const fcl::Transform3d& b_in_a);
  // How far the motion since entry e's pose can have carried its b node.
  double movedSince(const Entry& e, const NodeSphere& b_node) const;
  uint32_t currentPose() const { return static_cast<uint32_t>(poses_.size() - 1); }

  std::vector<Entry> front_, spare_;  // spare_: the next front's storage
  size_t fresh_size_ = 0;             // the front's size after the last fresh traversal

 private:
  struct Motion {
    fcl::Matrix3d turn;  // this pose's rotation less that pose's
    fcl::Vector3d shift;
    double turn_norm;  // Frobenius: at least the spectral norm
  };
  std::vector<fcl::Transform3d> poses_;  // since the last fresh traversal
  std::vector<Motion> since_;            // from each of poses_ to the current one
};

struct NearestTriangles {
  double distance_mm = 0;  // 0 when the surfaces cross
  int triangle_a = 0, triangle_b = 0;
  fcl::Vector3d point_a, point_b;  // the nearest points, in a's frame
};

class NearestFront : public TrackedFront {
 public:
  // The nearest triangles of a and b, b placed in a's frame by `b_in_a`;
  // `spheres_b`: nodeSpheresOf(b). The same a and b on every call.
  NearestTriangles query(const BoneHierarchy& a, const BoneHierarchy& b, const std::vector<NodeSphere>& spheres_b,
                         const fcl::Transform3d& b_in_a);

 private:
  int last_a_ = 0, last_b_ = 0;  // the nearest triangles last time: the first bound
};

}  // namespace osteon::collision
