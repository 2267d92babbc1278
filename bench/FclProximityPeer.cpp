#include "FclProximityPeer.h"

#include <algorithm>
#include <limits>

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

namespace osteon::collision {

struct FclProximityPeer::Impl {
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> objects;
  fcl::DynamicAABBTreeCollisionManagerd manager;
  std::vector<bool> moved;
  std::vector<size_t> crossing;  // per pair, as last computed
  Result result;
  size_t pairIndex(size_t a, size_t b) const {  // a < b, pairs in order (0,1), (0,2), …
    const size_t n = objects.size();
    return a * n - a * (a + 1) / 2 + (b - a - 1);
  }
};

FclProximityPeer::FclProximityPeer(const std::vector<TriangleMesh>& bones) : impl_(std::make_unique<Impl>()) {
  for (size_t n = 0; n < bones.size(); ++n) {
    auto model = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
    std::vector<fcl::Vector3d> vertices;
    for (const Point3f& p : bones[n].positions) vertices.emplace_back(p[0], p[1], p[2]);
    std::vector<fcl::Triangle> triangles;
    for (size_t t = 0; t + 2 < bones[n].indices.size(); t += 3)
      triangles.emplace_back(bones[n].indices[t], bones[n].indices[t + 1], bones[n].indices[t + 2]);
    model->beginModel();
    model->addSubModel(vertices, triangles);
    model->endModel();
    impl_->objects.push_back(std::make_unique<fcl::CollisionObjectd>(model, fcl::Transform3d::Identity()));
    impl_->objects.back()->setUserData(reinterpret_cast<void*>(n));
    impl_->manager.registerObject(impl_->objects.back().get());
  }
  impl_->manager.setup();
  const size_t pairs = bones.size() * (bones.size() - 1) / 2;
  impl_->result.distance_mm.assign(pairs, 0);
  impl_->result.colliding.assign(pairs, false);
  impl_->crossing.assign(pairs, 0);
  impl_->moved.assign(bones.size(), true);
}

FclProximityPeer::~FclProximityPeer() = default;

void FclProximityPeer::setPose(size_t bone, const Pose& pose) {
  fcl::Matrix3d r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r(i, j) = pose.rotation[i][j];
  fcl::Transform3d t = fcl::Transform3d::Identity();
  t.linear() = r;
  t.translation() = fcl::Vector3d(pose.translation_mm[0], pose.translation_mm[1], pose.translation_mm[2]);
  impl_->objects[bone]->setTransform(t);
  impl_->objects[bone]->computeAABB();
  impl_->moved[bone] = true;
}

const FclProximityPeer::Result& FclProximityPeer::query() {
  Impl& d = *impl_;
  d.manager.update();
  const size_t n = d.objects.size();
  for (size_t a = 0; a < n; ++a)
    for (size_t b = a + 1; b < n; ++b) {
      if (!d.moved[a] && !d.moved[b]) continue;
      fcl::DistanceRequestd request(true);  // with nearest points
      fcl::DistanceResultd distance;
      fcl::distance(d.objects[a].get(), d.objects[b].get(), request, distance);
      d.result.distance_mm[d.pairIndex(a, b)] = std::max(0.0, distance.min_distance);
      d.result.colliding[d.pairIndex(a, b)] = false;
      d.crossing[d.pairIndex(a, b)] = 0;
    }
  // Crossing triangles: every contact of each pair with a moved bone whose boxes touch.
  d.manager.collide(&d, [](fcl::CollisionObjectd* o1, fcl::CollisionObjectd* o2, void* data) {
    Impl& impl = *static_cast<Impl*>(data);
    size_t a = reinterpret_cast<size_t>(o1->getUserData()), b = reinterpret_cast<size_t>(o2->getUserData());
    if (a > b) std::swap(a, b);
    if (!impl.moved[a] && !impl.moved[b]) return false;
    fcl::CollisionRequestd request(std::numeric_limits<size_t>::max());
    fcl::CollisionResultd result;
    fcl::collide(o1, o2, request, result);
    impl.crossing[impl.pairIndex(a, b)] = result.numContacts();
    impl.result.colliding[impl.pairIndex(a, b)] = result.isCollision();
    return false;  // go on: every pair
  });
  d.result.crossing_pairs = 0;
  for (size_t c : d.crossing) d.result.crossing_pairs += c;
  d.moved.assign(n, false);
  return d.result;
}

}  // namespace osteon::collision
