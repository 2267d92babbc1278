// ProximityEngine computes distances with its own traversal of FCL's hierarchies,
// kept from query to query (core/collision/detail/TrackedFront.h); this compares it, step by
// step of random walks of real bone meshes, with FCL's public fcl::distance.
#include <gtest/gtest.h>

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include <algorithm>
#include <cstdio>
#include <limits>
#include <memory>
#include <random>

#include "collision/ProximityEngine.h"
#include "mesh/BoneMeshing.h"
#include "phantom/KneePhantom.h"

namespace osteon::collision {
namespace {

using Model = fcl::BVHModel<fcl::OBBRSSd>;

std::shared_ptr<Model> modelOf(const TriangleMesh& mesh) {
  auto model = std::make_shared<Model>();
  std::vector<fcl::Vector3d> vertices;
  for (const Point3f& p : mesh.positions) vertices.emplace_back(p[0], p[1], p[2]);
  std::vector<fcl::Triangle> triangles;
  for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3)
    triangles.emplace_back(mesh.indices[t], mesh.indices[t + 1], mesh.indices[t + 2]);
  model->beginModel();
  model->addSubModel(vertices, triangles);
  model->endModel();
  return model;
}

fcl::Transform3d transformOf(const Pose& pose) {
  fcl::Transform3d t = fcl::Transform3d::Identity();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) t.linear()(i, j) = pose.rotation[i][j];
  t.translation() = fcl::Vector3d(pose.translation_mm[0], pose.translation_mm[1], pose.translation_mm[2]);
  return t;
}

// The phantom's four bones at 1.4 mm voxels, simplified: real shapes, and pairs
// that touch (tibia–fibula) or lie close (femur–patella).
std::vector<TriangleMesh> phantomBones() {
  phantom::PhantomParams small;
  small.size = {128, 128, 40};
  auto knee = phantom::makeKneePhantom(small);
  EXPECT_TRUE(knee.ok());
  mesh::BoneMeshParams params;
  auto meshed = mesh::meshBones(knee->truth, params);
  EXPECT_TRUE(meshed.ok());
  return meshed->meshes;
}

std::vector<std::shared_ptr<Model>> modelsOf(const std::vector<TriangleMesh>& bones) {
  std::vector<std::shared_ptr<Model>> models;
  for (const TriangleMesh& b : bones) models.push_back(modelOf(b));
  return models;
}

// Compares every pair of the report with fcl::distance and fcl::collide at the
// same poses: distance and nearest points within 1e-6 mm; overlapping pairs at
// distance 0; the crossing triangles (searched in parts) exactly FCL's list.
void expectFclDistances(const ProximityReport& report, const std::vector<std::shared_ptr<Model>>& models,
                        const std::vector<Pose>& poses, int step, int& compared, int& apart, int& crossed) {
  for (const PairProximity& pair : report.pairs) {
    fcl::CollisionObjectd a(models[pair.a], transformOf(poses[pair.a]));
    fcl::CollisionObjectd c(models[pair.b], transformOf(poses[pair.b]));
    fcl::DistanceRequestd request;
    request.enable_nearest_points = true;
    fcl::DistanceResultd result;
    const double d = fcl::distance(&a, &c, request, result);
    fcl::CollisionRequestd contact_request;
    contact_request.num_max_contacts = std::numeric_limits<size_t>::max();
    fcl::CollisionResultd contacts;
    fcl::collide(&a, &c, contact_request, contacts);
    std::vector<std::pair<uint32_t, uint32_t>> crossing;
    for (size_t k = 0; k < contacts.numContacts(); ++k)
      crossing.emplace_back(contacts.getContact(k).b1, contacts.getContact(k).b2);
    std::sort(crossing.begin(), crossing.end());
    EXPECT_EQ(pair.overlapping_triangles, crossing) << "step " << step << " pair " << pair.a << "-" << pair.b;
    crossed += !crossing.empty();
    ++compared;
    if (pair.overlapping()) {
      EXPECT_LE(d, 1e-6) << "step " << step << " pair " << pair.a << "-" << pair.b;
      continue;
    }
    ++apart;
    ASSERT_NEAR(pair.distance_mm, d, 1e-6) << "step " << step << " pair " << pair.a << "-" << pair.b;
    for (int i = 0; i < 3; ++i) {
      ASSERT_NEAR(pair.nearest_a[i], result.nearest_points[0][i], 1e-6) << "step " << step;
      ASSERT_NEAR(pair.nearest_b[i], result.nearest_points[1][i], 1e-6) << "step " << step;
    }
  }
}

TEST(WarmStartedDistance, AgreesWithFclDistanceOverARandomWalk) {
  const std::vector<TriangleMesh> bones = phantomBones();
  ASSERT_EQ(bones.size(), 4u);
  auto engine = ProximityEngine::create(bones);
  ASSERT_TRUE(engine.ok()) << engine.error().message;
  const std::vector<std::shared_ptr<Model>> models = modelsOf(bones);

  std::mt19937 rng(2024);
  std::uniform_int_distribution<size_t> which(0, bones.size() - 1);
  std::uniform_real_distribution<double> step(-0.6, 0.6), turn(-0.01, 0.01);  // mm; rad
  std::vector<Pose> poses(bones.size());
  int compared = 0, apart = 0, crossed = 0;
  for (int s = 0; s < 2000; ++s) {
    const size_t b = which(rng);
    Pose& pose = poses[b];
    Vec3 move{step(rng), step(rng), step(rng)};
    for (int a = 0; a < 3; ++a)
      if (std::abs(pose.translation_mm[a] + move[a]) > 8) move[a] = -move[a];  // stay near the joint
    const Vec3 axis = normalized(Vec3{step(rng), step(rng), step(rng) + 1e-3});
    pose = Pose{axisAngleRotation(axis, turn(rng)), move} * pose;
    (*engine)->setPose(b, pose);
    const ProximityReport report = (*engine)->query();
    expectFclDistances(report, models, poses, s, compared, apart, crossed);
    if (HasFatalFailure()) return;
  }
  size_t triangles = 0;
  for (const TriangleMesh& b : bones) triangles += b.triangleCount();
  std::printf("%d pairs compared over 2000 steps (%d apart, the rest overlapping), %zu triangles\n", compared, apart,
              triangles);
  RecordProperty("pairs_compared", compared);
  RecordProperty("pairs_apart", apart);
  EXPECT_EQ(compared, 2000 * 6);
  EXPECT_GT(apart, 2000);
  EXPECT_GT(crossed, 100);
}

// As a drag of all bones at once: every bone moves every step (so every pair is
// computed from its kept front), and now and then one jumps 15 mm and turns 10°
// (the motion bounds then send most of its pairs' front back to be looked at).
TEST(WarmStartedDistance, AgreesWithFclDistanceWhenAllBonesMoveAndSomeJump) {
  const std::vector<TriangleMesh> bones = phantomBones();
  ASSERT_EQ(bones.size(), 4u);
  auto engine = ProximityEngine::create(bones);
  ASSERT_TRUE(engine.ok()) << engine.error().message;
  const std::vector<std::shared_ptr<Model>> models = modelsOf(bones);

  std::mt19937 rng(77);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<Pose> poses(bones.size());
  int compared = 0, apart = 0, crossed = 0;
  for (int s = 0; s < 600; ++s) {
    for (size_t b = 0; b < bones.size(); ++b) {
      const bool jump = s % 50 == 49 && b == static_cast<size_t>(s / 50) % bones.size();
      const double reach = jump ? 15 : 0.3, angle = jump ? 10 * M_PI / 180 : 0.004;
      Vec3 move{reach * u(rng), reach * u(rng), reach * u(rng)};
      for (int a = 0; a < 3; ++a)
        if (std::abs(poses[b].translation_mm[a] + move[a]) > 10) move[a] = -move[a];  // stay near the joint
      const Vec3 axis = normalized(Vec3{u(rng), u(rng), u(rng) + 1e-3});
      poses[b] = Pose{axisAngleRotation(axis, angle * u(rng)), move} * poses[b];
      (*engine)->setPose(b, poses[b]);
    }
    expectFclDistances((*engine)->query(), models, poses, s, compared, apart, crossed);
    if (HasFatalFailure()) return;
  }
  std::printf("%d pairs compared (%d apart, %d crossing)\n", compared, apart, crossed);
  EXPECT_EQ(compared, 600 * 6);
  EXPECT_GT(apart, 1200);
  EXPECT_GT(crossed, 100);
}

}  // namespace
}  // namespace osteon::collision
