#pragma once
// Distances, nearest points and overlapping triangles between bones (FCL).
// FCL's types stay inside the collision module's sources.

#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include "common/Expected.h"
#include "common/Pose.h"
#include "common/TriangleMesh.h"

namespace osteon::collision {

struct PairProximity {
  size_t a = 0, b = 0;      // bone indices, a < b
  double distance_mm = 0;   // between the surfaces; 0 when they intersect
  Vec3 nearest_a{0, 0, 0};  // world (LPS mm): the closest points, or a point of contact
  Vec3 nearest_b{0, 0, 0};
  bool intersecting = false;  // the surfaces cross
  bool inside = false;        // no crossing, but one bone lies wholly inside the other
  bool a_inside_b = false;    // with inside: a lies in b (false: b in a)
  // Every pair of crossing triangles: (triangle index in bone a, in bone b).
  std::vector<std::pair<uint32_t, uint32_t>> overlapping_triangles;
  // When they overlap (the surfaces closed): how deep the deepest point of one
  // surface lies inside the other bone, where (world), and the volume both share.
  double penetration_mm = 0;
  Vec3 deepest_point{0, 0, 0};
  bool deepest_on_a = true;  // that point lies on a's surface, inside b; false: on b's, inside a
  double overlap_ml = 0;

  bool overlapping() const { return intersecting || inside; }
};

struct ProximityReport {
  std::vector<PairProximity> pairs;    // every pair (a, b), a < b, in order
  int64_t broad_phase_candidates = 0;  // pairs whose bounding boxes touched
  int64_t pairs_computed = 0;          // the rest were unchanged since the last query
};

struct ProximityOptions {
  // Penetration depth and overlap volume of overlapping pairs (off: crossing
  // triangles only, as before; the benchmark measures both).
  bool measure_penetration = true;
};

// Positions and distances in mm, in the frame the meshes and poses share (LPS).
// Not thread-safe: query() and pairsCloserThan() are const but update the
// engine's caches (the warm start, unchanged pairs, the broad phase), so one
// engine serves one thread at a time; ProximityWorker gives it a thread of its own.
class ProximityEngine {
 public:
  // Builds one OBBRSS bounding-volume hierarchy per bone (and a sphere per node
  // for the distance search's motion bounds), once. Errors name the
  // bone whose mesh FCL refuses (empty, bad indices).
  static Expected<std::unique_ptr<ProximityEngine>> create(const std::vector<TriangleMesh>& bones,
                                                           const ProximityOptions& options = {});
  // What create refuses, found without building anything (to refuse bad meshes
  // before a window opens while the hierarchies are built on a worker).
  static Status checkMeshes(const std::vector<TriangleMesh>& bones);
  ~ProximityEngine();

  size_t boneCount() const;
  void setPose(size_t bone, const Pose& pose);
  const Pose& pose(size_t bone) const;

  // All pairs: distance and nearest points; for pairs whose boxes overlap (the
  // broad phase, FCL's dynamic AABB tree), the complete list of crossing triangles;
  // for overlapping pairs, the penetration depth and overlap volume
  // (collision/Penetration.h: each bone's distance field is built the first time
  // it overlaps another, 0.1–0.5 s once).
  // Pairs of bones that have not moved since the last query are reused, not recomputed.
  ProximityReport query() const;

  // Pairs whose surfaces are closer than `tolerance_mm` (or overlap); the broad
  // phase prunes pairs whose inflated boxes stay apart.
  std::vector<std::pair<size_t, size_t>> pairsCloserThan(double tolerance_mm) const;

 private:
  struct Impl;
  explicit ProximityEngine(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace osteon::collision
