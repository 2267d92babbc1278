// FCL is included here and in detail/ (TrackedFront, the nearest-triangle search kept
// between queries, and CrossingSearch); its types stay in the collision module.
#include "collision/ProximityEngine.h"

#include <algorithm>
#include <array>
#include <limits>

#include "collision/Penetration.h"
#include "common/WorkerPool.h"
#include "detail/CrossingSearch.h"
#include "detail/TrackedFront.h"

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/geometry/bvh/BVH_model.h>

namespace osteon::collision {
namespace {

using Model = BoneHierarchy;

// Surfaces closer than this may touch or cross: only then are crossing triangles listed.
constexpr double kContactDistanceMm = 1e-9;
// Each pair in contact's crossing search is cut into about this many parts: enough
// for the cores to share one large contact evenly.
constexpr size_t kCrossingSearchParts = 16;

fcl::Vector3d toFcl(const Vec3& v) { return {v[0], v[1], v[2]}; }
Vec3 fromFcl(const fcl::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

fcl::Transform3d toFcl(const Pose& pose) {
  fcl::Matrix3d r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r(i, j) = pose.rotation[i][j];
  fcl::Transform3d t = fcl::Transform3d::Identity();
  t.linear() = r;
  t.translation() = toFcl(pose.translation_mm);
  return t;
}

// A point where two crossing triangles meet: where an edge of one passes through
// the other (one always does when they cross), else the first's centroid.
Vec3 pointOfContact(const std::array<Vec3, 3>& s, const std::array<Vec3, 3>& t) {
  auto edgeThrough = [](const std::array<Vec3, 3>& edges, const std::array<Vec3, 3>& tri, Vec3& hit) {
    const Vec3 n = cross(tri[1] - tri[0], tri[2] - tri[0]);
    for (int e = 0; e < 3; ++e) {
      const Vec3 &p = edges[static_cast<size_t>(e)], &q = edges[static_cast<size_t>((e + 1) % 3)];
      const double dp = dot(n, p - tri[0]), dq = dot(n, q - tri[0]);
      if ((dp > 0) == (dq > 0) || dp == dq) continue;
      const Vec3 x = p + (dp / (dp - dq)) * (q - p);
      // Inside the triangle: on the inner side of each of its edges.
      bool inside = true;
      for (int k = 0; k < 3 && inside; ++k) {
        const Vec3 &u = tri[static_cast<size_t>(k)], &v = tri[static_cast<size_t>((k + 1) % 3)];
        inside = dot(cross(v - u, x - u), n) >= 0;
      }
      if (inside) {
        hit = x;
        return true;
      }
    }
    return false;
  };
  Vec3 hit;
  if (edgeThrough(s, t, hit) || edgeThrough(t, s, hit)) return hit;
  return (1.0 / 3) * (s[0] + s[1] + s[2]);
}

}  // namespace

struct ProximityEngine::Impl {
  struct Bone {
    std::shared_ptr<Model> model;
    std::vector<NodeSphere> spheres;  // one per hierarchy node: the distance front's motion bounds
    std::unique_ptr<fcl::CollisionObjectd> object;
    Pose pose;
    // Its vertices and triangles in its own frame (the warm start, the containment
    // test), and what penetration depth and overlap volume read.
    std::unique_ptr<SolidBone> solid;
    const std::vector<Vec3>& vertices() const { return solid->vertices(); }
    const std::vector<Triangle>& triangles() const { return solid->triangles(); }
    uint64_t pose_version = 0;  // bumped by every setPose
  };
  std::vector<Bone> bones;
  ProximityOptions options;
  mutable fcl::DynamicAABBTreeCollisionManagerd manager;
  // Per pair (a · n + b), where the last distance traversal stopped: the next
  // query looks again only where the motion since may have brought the bones
  // nearer (detail/TrackedFront.h).
  mutable std::vector<NearestFront> nearest_fronts;
  // The last report's pairs and the pose versions they were computed for: a pair
  // whose two bones have not moved since is not computed again (while a user drags
  // one bone, only its pairs change).
  mutable std::vector<PairProximity> cached;
  mutable std::vector<std::pair<uint64_t, uint64_t>> cached_versions;
  // Kept between queries: a thread started per round would cost ≈ 50 µs of each.
  mutable WorkerPool pool;
  // Per report pair and side (a in b, b in a), what its depth walk marks (made on first overlap).
  mutable std::vector<std::unique_ptr<WalkScratch>> walk_scratch;

  // Whether world point p lies inside bone b's closed surface (ray parity along +x
  // in b's own frame).
  bool contains(const Bone& b, const Vec3& p_world) const {
    const Vec3 p = transposed(b.pose.rotation) * (p_world - b.pose.translation_mm);
    int crossings = 0;
    for (const auto& t : b.triangles()) {
      const Vec3 &v0 = b.vertices()[t[0]], &v1 = b.vertices()[t[1]], &v2 = b.vertices()[t[2]];
      // Intersect the ray p + s·x (s > 0) with the triangle: solve in the y-z plane.
      const double d = (v1[1] - v0[1]) * (v2[2] - v0[2]) - (v2[1] - v0[1]) * (v1[2] - v0[2]);
      if (d == 0) continue;
      const double u = ((p[1] - v0[1]) * (v2[2] - v0[2]) - (v2[1] - v0[1]) * (p[2] - v0[2])) / d;
      const double w = ((v1[1] - v0[1]) * (p[2] - v0[2]) - (p[1] - v0[1]) * (v1[2] - v0[2])) / d;
      if (u < 0 || w < 0 || u + w > 1) continue;
      const double x = v0[0] + u * (v1[0] - v0[0]) + w * (v2[0] - v0[0]);
      crossings += x > p[0];
    }
    return crossings % 2 == 1;
  }

  NearestFront& nearestFront(const PairProximity& pair) const { return nearest_fronts[pair.a * bones.size() + pair.b]; }

  // Distance and nearest points (or 0 where the surfaces cross).
  void measureDistance(PairProximity& pair) const {
    const Bone &a = bones[pair.a], &b = bones[pair.b];
    const fcl::Transform3d& tf_a = a.object->getTransform();
    const NearestTriangles nearest = nearestFront(pair).query(*a.model, *b.model, b.spheres,
                                                              tf_a.inverse(Eigen::Isometry) * b.object->getTransform());
    pair.distance_mm = std::max(0.0, nearest.distance_mm);
    pair.nearest_a = fromFcl(tf_a * nearest.point_a);
    pair.nearest_b = fromFcl(tf_a * nearest.point_b);
  }

  // Surfaces apart cannot cross: the costly listing of crossing triangles runs
  // only where the distance is 0 and the boxes touch.
  static bool inContact(const PairProximity& pair, bool boxes_touch) {
    return boxes_touch && pair.distance_mm <= kContactDistanceMm;
  }

  // A pair of hierarchy nodes (a's, b's) from which to list crossing triangles.
  struct SearchStart {
    size_t pair;  // index in the report
    int node_a, node_b;
  };

  CrossingSearch crossingSearch(const PairProximity& pair) const {
    const Bone &a = bones[pair.a], &b = bones[pair.b];
    return CrossingSearch(*a.model, *b.model,
                          a.object->getTransform().inverse(Eigen::Isometry) * b.object->getTransform());
  }

  // The pair's crossing search cut into about `parts` parts, so that one pair's
  // search can be shared by all cores.
  void addSearchStarts(size_t index, const PairProximity& pair, size_t parts, std::vector<SearchStart>& starts) const {
    for (const auto& [na, nb] : crossingSearch(pair).parts(parts)) starts.push_back({index, na, nb});
  }

  // Every pair of crossing triangles under one search start.
  CrossingList crossingsFrom(const PairProximity& pair, int node_a, int node_b) const {
    CrossingList crossing;
    crossingSearch(pair).collect(node_a, node_b, crossing);
    return crossing;
  }

  // Once the pair's crossing triangles are listed (sorted): whether the surfaces
  // cross and where, else whether one bone lies wholly inside the other. Returns
  // whether the pair overlaps.
  bool settleContact(PairProximity& pair, bool boxes_touch) const {
    const Bone &a = bones[pair.a], &b = bones[pair.b];
    if (!pair.overlapping_triangles.empty()) {
      pair.intersecting = true;
      pair.distance_mm = 0;
      const auto [ta, tb] = pair.overlapping_triangles.front();
      std::array<Vec3, 3> sa, sb;
      for (size_t e = 0; e < 3; ++e) {
        sa[e] = a.pose.apply(a.vertices()[a.triangles()[ta][e]]);
        sb[e] = b.pose.apply(b.vertices()[b.triangles()[tb][e]]);
      }
      pair.nearest_a = pair.nearest_b = pointOfContact(sa, sb);
      return true;
    }
    // A bone can only lie inside another whose box holds its box.
    const fcl::AABBd &box_a = a.object->getAABB(), &box_b = b.object->getAABB();
    bool a_in_b = false, b_in_a = false;
    if (boxes_touch && box_b.contain(box_a)) a_in_b = contains(b, a.pose.apply(a.vertices().front()));
    if (boxes_touch && !a_in_b && box_a.contain(box_b)) b_in_a = contains(a, b.pose.apply(b.vertices().front()));
    pair.inside = a_in_b || b_in_a;
    pair.a_inside_b = a_in_b;
    return pair.inside;
  }

  // One side of an overlapping pair's penetration depth and volume.
  SurfaceInside measureSide(const PairProximity& pair, OverlapSide side, WalkScratch& scratch) const {
    const Bone &a = bones[pair.a], &b = bones[pair.b];
    const bool a_in_b = pair.inside && pair.a_inside_b, b_in_a = pair.inside && !pair.a_inside_b;
    return measureSurfaceInside(side, *a.solid, a.pose, *b.solid, b.pose, pair.overlapping_triangles, a_in_b, b_in_a,
                                scratch);
  }

  // query()'s phases (below).
  struct Query;
  struct SideTask {  // one side of a pair's depth and volume
    size_t pair;
    int side;  // 0: a inside b, 1: b inside a
  };
  Query plan() const;
  void runRounds(Query& q) const;
  void runRound(Query& q, const std::vector<size_t>& searched, const std::vector<SideTask>& sides,
                const std::vector<size_t>& distances) const;
  WalkScratch& scratchFor(size_t pair, int side) const;
  void finish(Query& q) const;

  // Distance, crossings and containment of one pair, on this thread (no depth).
  void narrowPhase(PairProximity& pair, bool boxes_touch) const {
    measureDistance(pair);
    if (inContact(pair, boxes_touch)) {
      pair.overlapping_triangles = crossingsFrom(pair, 0, 0);
      std::sort(pair.overlapping_triangles.begin(), pair.overlapping_triangles.end());
    }
    settleContact(pair, boxes_touch);
  }
};

ProximityEngine::ProximityEngine(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
ProximityEngine::~ProximityEngine() = default;

Status ProximityEngine::checkMeshes(const std::vector<TriangleMesh>& meshes) {
  for (const TriangleMesh& m : meshes) {
    if (m.indices.empty()) return badInput("bone '" + m.name + "': its mesh has no triangles");
    for (size_t t = 0; t + 2 < m.indices.size(); t += 3)
      if (std::max({m.indices[t], m.indices[t + 1], m.indices[t + 2]}) >= m.positions.size())
        return badInput("bone '" + m.name + "': triangle " + std::to_string(t / 3) +
                        " names a vertex that is not there");
  }
  return {};
}

Expected<std::unique_ptr<ProximityEngine>> ProximityEngine::create(const std::vector<TriangleMesh>& meshes,
                                                                   const ProximityOptions& options) {
  if (Status s = checkMeshes(meshes); !s) return s.error();
  auto impl = std::make_unique<Impl>();
  impl->options = options;
  for (size_t n = 0; n < meshes.size(); ++n) {
    const TriangleMesh& m = meshes[n];
    Impl::Bone bone;
    std::vector<fcl::Vector3d> vertices;
    std::vector<Vec3> local;
    vertices.reserve(m.positions.size());
    local.reserve(m.positions.size());
    for (const Point3f& p : m.positions) {
      vertices.emplace_back(p[0], p[1], p[2]);
      local.push_back({p[0], p[1], p[2]});
    }
    std::vector<fcl::Triangle> triangles;
    std::vector<Triangle> faces;
    for (size_t t = 0; t + 2 < m.indices.size(); t += 3) {
      triangles.emplace_back(m.indices[t], m.indices[t + 1], m.indices[t + 2]);
      faces.push_back({m.indices[t], m.indices[t + 1], m.indices[t + 2]});
    }
    bone.model = std::make_shared<Model>();
    if (bone.model->beginModel(static_cast<int>(triangles.size()), static_cast<int>(vertices.size())) != fcl::BVH_OK ||
        bone.model->addSubModel(vertices, triangles) != fcl::BVH_OK || bone.model->endModel() != fcl::BVH_OK)
      return internalError("bone '" + m.name + "': FCL could not build its bounding-volume hierarchy");
    bone.spheres = nodeSpheresOf(*bone.model);
    bone.object = std::make_unique<fcl::CollisionObjectd>(bone.model, fcl::Transform3d::Identity());
    bone.object->setUserData(reinterpret_cast<void*>(n));
    bone.solid = std::make_unique<SolidBone>(std::move(local), std::move(faces));
    impl->bones.push_back(std::move(bone));
  }
  impl->nearest_fronts.resize(meshes.size() * meshes.size());
  for (Impl::Bone& b : impl->bones) impl->manager.registerObject(b.object.get());
  impl->manager.setup();
  return std::unique_ptr<ProximityEngine>(new ProximityEngine(std::move(impl)));
}

size_t ProximityEngine::boneCount() const { return impl_->bones.size(); }
const Pose& ProximityEngine::pose(size_t bone) const { return impl_->bones.at(bone).pose; }

void ProximityEngine::setPose(size_t bone, const Pose& pose) {
  Impl::Bone& b = impl_->bones.at(bone);
  b.pose = pose;
  ++b.pose_version;
  b.object->setTransform(toFcl(pose));
  b.object->computeAABB();
}

// One query as it goes, in three rounds on all cores (pairs only read the shared
// models and transforms). Round one: the crossing search of each pair that crossed
// last time (most likely it still does, and then its distance is 0 and not needed),
// cut into parts, and every other pair's distance. Round two, what round one
// showed is needed: the depth and volume of the pairs found crossing, the distance
// of a pair that no longer crosses, the crossing search of a pair newly in contact.
// Round three: the depth and volume of the pairs round two found overlapping.
// Each round waits for the pool's loop to end: nothing spins. (The depth walks
// used to wait in round one for their pair's search, spinning: on 2 cores that
// was 1-5 % faster at the median and 3-10 % at the 90th percentile.)
struct ProximityEngine::Impl::Query {
  ProximityReport report;
  std::vector<bool> boxes_touch;      // a · n + b
  std::vector<size_t> stale;          // report pairs whose bones moved since they were computed
  std::vector<size_t> searched;       // round one: their crossings listed
  std::vector<size_t> distances;      // round one: their distances measured
  std::vector<SurfaceInside> inside;  // per pair and side: its depth walk's result

  size_t n = 0;  // bones
  bool touch(const PairProximity& pair) const { return boxes_touch[pair.a * n + pair.b]; }
};

ProximityEngine::Impl::Query ProximityEngine::Impl::plan() const {
  Query q;
  q.n = bones.size();
  q.boxes_touch.assign(q.n * q.n, false);
  manager.update();
  struct Candidates {
    std::vector<bool>* touch;
    size_t n;
    int64_t count = 0;
  } candidates{&q.boxes_touch, q.n};
  manager.collide(&candidates, [](fcl::CollisionObjectd* o1, fcl::CollisionObjectd* o2, void* data) {
    auto* c = static_cast<Candidates*>(data);
    const size_t a = reinterpret_cast<size_t>(o1->getUserData()), b = reinterpret_cast<size_t>(o2->getUserData());
    (*c->touch)[std::min(a, b) * c->n + std::max(a, b)] = true;
    ++c->count;
    return false;  // keep going: every candidate pair
  });
  q.report.broad_phase_candidates = candidates.count;
  for (size_t a = 0; a < q.n; ++a)
    for (size_t b = a + 1; b < q.n; ++b) {
      q.report.pairs.emplace_back();
      q.report.pairs.back().a = a;
      q.report.pairs.back().b = b;
    }
  cached.resize(q.report.pairs.size());
  cached_versions.resize(q.report.pairs.size(), {UINT64_MAX, UINT64_MAX});
  for (size_t i = 0; i < q.report.pairs.size(); ++i) {
    const PairProximity& p = q.report.pairs[i];
    const std::pair<uint64_t, uint64_t> versions{bones[p.a].pose_version, bones[p.b].pose_version};
    if (cached_versions[i] == versions) {
      q.report.pairs[i] = cached[i];
    } else {
      q.stale.push_back(i);
      cached_versions[i] = versions;
    }
  }
  for (size_t i : q.stale)
    (q.touch(q.report.pairs[i]) && cached[i].intersecting ? q.searched : q.distances).push_back(i);
  // The largest distances first (their fronts' sizes, the work they had last
  // time), so that the round does not end on one core.
  std::stable_sort(q.distances.begin(), q.distances.end(), [&](size_t x, size_t y) {
    return nearestFront(q.report.pairs[x]).size() > nearestFront(q.report.pairs[y]).size();
  });
  q.inside.resize(2 * q.report.pairs.size());
  walk_scratch.resize(2 * q.report.pairs.size());
  return q;
}

WalkScratch& ProximityEngine::Impl::scratchFor(size_t pair, int side) const {
  std::unique_ptr<WalkScratch>& scratch = walk_scratch[2 * pair + static_cast<size_t>(side)];
  if (!scratch) scratch = std::make_unique<WalkScratch>();
  return *scratch;
}

// One round, in one loop: the crossing searches of `searched` (cut into parts)
// first, then the depth walks of `sides`, then the distances of `measured`; then
// each searched pair's parts gathered (sorted) into its crossings.
void ProximityEngine::Impl::runRound(Query& q, const std::vector<size_t>& searched, const std::vector<SideTask>& sides,
                                     const std::vector<size_t>& distances) const {
  std::vector<SearchStart> starts;
  for (size_t i : searched) addSearchStarts(i, q.report.pairs[i], kCrossingSearchParts, starts);
  std::vector<CrossingList> found(starts.size());
  const size_t searches = starts.size(), measured = distances.size();
  pool.parallelFor(0, static_cast<int64_t>(searches + sides.size() + measured), [&](int64_t t) {
    size_t k = static_cast<size_t>(t);
    if (k < searches) {
      found[k] = crossingsFrom(q.report.pairs[starts[k].pair], starts[k].node_a, starts[k].node_b);
      return;
    }
    k -= searches;
    if (k < sides.size()) {
      const SideTask& s = sides[k];
      q.inside[2 * s.pair + static_cast<size_t>(s.side)] = measureSide(
          q.report.pairs[s.pair], s.side ? OverlapSide::kBInsideA : OverlapSide::kAInsideB, scratchFor(s.pair, s.side));
      return;
    }
    measureDistance(q.report.pairs[distances[k - sides.size()]]);
  });
  for (size_t k = 0; k < starts.size(); ++k) {
    CrossingList& crossing = q.report.pairs[starts[k].pair].overlapping_triangles;
    crossing.insert(crossing.end(), found[k].begin(), found[k].end());
  }
  for (size_t i : searched)
    std::sort(q.report.pairs[i].overlapping_triangles.begin(), q.report.pairs[i].overlapping_triangles.end());
}

void ProximityEngine::Impl::runRounds(Query& q) const {
  const bool depth = options.measure_penetration;
  runRound(q, q.searched, {}, q.distances);
  std::vector<SideTask> crossing_sides;
  std::vector<size_t> no_longer_crossing, newly_in_contact;
  for (size_t i : q.searched) {
    PairProximity& pair = q.report.pairs[i];
    if (pair.overlapping_triangles.empty()) {
      no_longer_crossing.push_back(i);
      continue;
    }
    settleContact(pair, true);
    if (depth)
      for (int side : {0, 1}) crossing_sides.push_back({i, side});
  }
  for (size_t i : q.distances)
    if (inContact(q.report.pairs[i], q.touch(q.report.pairs[i]))) newly_in_contact.push_back(i);
  runRound(q, newly_in_contact, crossing_sides, no_longer_crossing);
  std::vector<SideTask> overlap_sides;
  for (size_t i : q.stale) {
    PairProximity& pair = q.report.pairs[i];
    if (pair.intersecting) continue;  // settled in round one
    if (settleContact(pair, q.touch(pair)) && depth)
      for (int side : {0, 1}) overlap_sides.push_back({i, side});
  }
  runRound(q, {}, overlap_sides, {});
}

void ProximityEngine::Impl::finish(Query& q) const {
  if (options.measure_penetration)
    for (size_t i : q.stale) {
      PairProximity& pair = q.report.pairs[i];
      if (!pair.overlapping()) continue;
      const Penetration p = combineSides(q.inside[2 * i], q.inside[2 * i + 1]);
      pair.penetration_mm = p.depth_mm;
      pair.deepest_point = p.deepest_lps_mm;
      pair.deepest_on_a = p.deepest_on_a;
      pair.overlap_ml = p.overlap_ml;
    }
  for (size_t i : q.stale) cached[i] = q.report.pairs[i];
  q.report.pairs_computed = static_cast<int64_t>(q.stale.size());
}

ProximityReport ProximityEngine::query() const {
  Impl::Query q = impl_->plan();
  impl_->runRounds(q);
  impl_->finish(q);
  return std::move(q.report);
}

std::vector<std::pair<size_t, size_t>> ProximityEngine::pairsCloserThan(double tolerance_mm) const {
  impl_->manager.update();
  std::vector<std::pair<size_t, size_t>> close;
  const size_t n = impl_->bones.size();
  for (size_t a = 0; a < n; ++a)
    for (size_t b = a + 1; b < n; ++b) {
      const fcl::AABBd& ba = impl_->bones[a].object->getAABB();
      fcl::AABBd bb = impl_->bones[b].object->getAABB();
      bb.expand(fcl::Vector3d::Constant(tolerance_mm));
      if (!ba.overlap(bb)) continue;  // the boxes alone keep this pair apart
      PairProximity pair;
      pair.a = a;
      pair.b = b;
      impl_->narrowPhase(pair, true);
      if (pair.overlapping() || pair.distance_mm < tolerance_mm) close.emplace_back(a, b);
    }
  return close;
}

}  // namespace osteon::collision
