#pragma once
// How deep two overlapping closed bones are in each other, and the volume they
// share: what a surgeon pushing a fragment needs ("0.8 mm too deep"), which FCL
// (distance 0 at contact, depth for convex shapes only) and PQP do not give.

#include <cstdint>
#include <limits>
#include <memory>
#include <mutex>
#include <utility>
#include <vector>

#include "collision/SignedDistanceField.h"
#include "common/Pose.h"

namespace osteon::collision {

// A closed bone surface in its own frame, with the triangles around each vertex
// (to walk from the crossing triangles over the part inside the other bone) and
// its signed distance field, built on first use.
class SolidBone {
 public:
  SolidBone(std::vector<Vec3> vertices, std::vector<Triangle> triangles);

  const std::vector<Vec3>& vertices() const { return vertices_; }
  const std::vector<Triangle>& triangles() const { return triangles_; }
  // Calls visit(t) for each triangle that shares a vertex with triangle t.
  template <class Visit>
  void forEachNeighbour(uint32_t t, Visit&& visit) const {
    for (uint32_t v : triangles_[t])
      for (uint32_t n = first_around_[v]; n < first_around_[v + 1]; ++n) visit(around_[n]);
  }
  // Thread-safe: the first caller builds it (0.4–1 s for a full-resolution bone), the rest wait.
  const SignedDistanceField& distanceField() const;
  // Its triangles wind clockwise seen from outside (a mesh from elsewhere may):
  // the volumes it spans count with the opposite sign.
  bool inwardFacing() const { return inward_facing_; }

 private:
  std::vector<Vec3> vertices_;
  std::vector<Triangle> triangles_;
  // The triangles around vertex v: around_[first_around_[v] .. first_around_[v + 1]).
  std::vector<uint32_t> first_around_, around_;
  bool inward_facing_ = false;
  mutable std::once_flag built_;
  mutable std::unique_ptr<SignedDistanceField> field_;
};

struct Penetration {
  double depth_mm = 0;           // how deep the deepest point of one surface lies inside the other bone
  Vec3 deepest_lps_mm{0, 0, 0};  // that point (world)
  bool deepest_on_a = true;      // it lies on a's surface (inside b); false: on b's, inside a
  double overlap_ml = 0;         // the volume inside both
};

// One surface's part inside the other bone: half of what measurePenetration
// combines, so that the two halves can run on two threads.
struct SurfaceInside {
  double least_distance =
      std::numeric_limits<double>::infinity();  // the field's value at the deepest sample (< 0 inside)
  Vec3 deepest_lps_mm{0, 0, 0};
  double six_volume = 0;  // six times the signed volume the part spans with the overlap's origin
};

// What one walk marks, kept between walks so that each starts without clearing
// (or allocating) arrays the size of the bone: an entry is set when it holds the
// walk's stamp. One per thread at a time.
struct WalkScratch {
  uint32_t stamp = 0;
  std::vector<uint32_t> queued_at, sampled_at;  // per triangle, per vertex: the stamp of the walk that reached it
  std::vector<float> vertex_value;
  std::vector<uint32_t> queue;
  std::vector<Vec3> points;
  std::vector<double> values;
};

enum class OverlapSide { kAInsideB, kBInsideA };

// One side of measurePenetration (same arguments): a's surface inside b, or b's inside a.
SurfaceInside measureSurfaceInside(OverlapSide side, const SolidBone& a, const Pose& pose_a, const SolidBone& b,
                                   const Pose& pose_b, const std::vector<std::pair<uint32_t, uint32_t>>& crossing,
                                   bool a_inside_b, bool b_inside_a, WalkScratch& scratch);
// The depth and volume from the two sides.
Penetration combineSides(const SurfaceInside& a_in_b, const SurfaceInside& b_in_a);

// For two bones whose surfaces cross (`crossing`: pairs of triangle indices, a's
// then b's, as ProximityEngine lists them) or of which one lies wholly inside the
// other (a_inside_b, b_inside_a). Walks each surface from the crossing triangles
// outwards over its part inside the other bone, on sub-triangles at most the other
// field's spacing across: the depth is the deepest sample; the parts, cut where the
// field changes sign, are the overlap's closed boundary, so the volume is what they
// span with one origin (the divergence theorem), with no grid to sample.
Penetration measurePenetration(const SolidBone& a, const Pose& pose_a, const SolidBone& b, const Pose& pose_b,
                               const std::vector<std::pair<uint32_t, uint32_t>>& crossing, bool a_inside_b,
                               bool b_inside_a);

}  // namespace osteon::collision
