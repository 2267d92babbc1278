// Analytic boxes whose distances, nearest points and crossing triangles are known.
#include "collision/ProximityEngine.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "collision/ProximityWorker.h"
#include "collision/SignedDistanceField.h"
#include "support/AnalyticMeshes.h"

namespace osteon::collision {
namespace {

TriangleMesh cube(const std::string& name, float h) { return test::cubeMesh(name, h); }

Mat3 rotation(const Vec3& axis, double angle) { return axisAngleRotation(axis, angle); }

void expectNear(const Vec3& a, const Vec3& b, double tolerance) {
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(a[i], b[i], tolerance) << "component " << i;
}

std::unique_ptr<ProximityEngine> engineFor(const std::vector<TriangleMesh>& meshes) {
  auto engine = ProximityEngine::create(meshes);
  EXPECT_TRUE(engine.ok());
  return std::move(*engine);
}

TEST(ProximityEngine, VertexToFaceDistanceAndNearestPointsInWorldCoordinates) {
  // B is turned so that its vertex (1, 1, 1) points at A's +x face: the closest
  // points are that vertex and its foot on the face, `gap` apart.
  const Vec3 diagonal{1, 1, 1}, minus_x{-1, 0, 0};
  const Vec3 axis{diagonal[1] * minus_x[2] - diagonal[2] * minus_x[1],
                  diagonal[2] * minus_x[0] - diagonal[0] * minus_x[2],
                  diagonal[0] * minus_x[1] - diagonal[1] * minus_x[0]};
  const Mat3 turn = rotation(axis, std::acos(-1 / std::sqrt(3.0)));
  const double gap = 0.75;
  auto engine = engineFor({cube("a", 1), cube("b", 1)});
  for (const Pose& world :
       {Pose{}, Pose{rotation({0.3, -1, 2}, 1.1), {12.5, -40, 7}}, Pose{rotation({1, 1, 0}, -2.4), {-3, 0.25, 100}}}) {
    engine->setPose(0, world);
    engine->setPose(1, world * Pose{turn, {1 + gap + std::sqrt(3.0), 0, 0}});
    const ProximityReport r = engine->query();
    ASSERT_EQ(r.pairs.size(), 1u);
    const PairProximity& p = r.pairs[0];
    EXPECT_FALSE(p.overlapping());
    EXPECT_NEAR(p.distance_mm, gap, 1e-6);
    expectNear(p.nearest_a, world.apply({1, 0, 0}), 1e-6);
    expectNear(p.nearest_b, world.apply({1 + gap, 0, 0}), 1e-6);
  }
}

// Separating-axis test of two triangles (no shared plane in these tests).
bool trianglesCross(const std::array<Vec3, 3>& t, const std::array<Vec3, 3>& u) {
  auto cross = [](const Vec3& a, const Vec3& b) {
    return Vec3{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
  };
  auto dot = [](const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; };
  std::vector<Vec3> axes{cross(t[1] - t[0], t[2] - t[0]), cross(u[1] - u[0], u[2] - u[0])};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) axes.push_back(cross(t[(i + 1) % 3] - t[i], u[(j + 1) % 3] - u[j]));
  for (const Vec3& axis : axes) {
    if (dot(axis, axis) < 1e-18) continue;
    double t0 = 1e300, t1 = -1e300, u0 = 1e300, u1 = -1e300;
    for (const Vec3& p : t) t0 = std::min(t0, dot(axis, p)), t1 = std::max(t1, dot(axis, p));
    for (const Vec3& p : u) u0 = std::min(u0, dot(axis, p)), u1 = std::max(u1, dot(axis, p));
    if (t1 < u0 || u1 < t0) return false;
  }
  return true;
}

std::array<Vec3, 3> worldTriangle(const TriangleMesh& m, size_t t, const Pose& pose) {
  std::array<Vec3, 3> out;
  for (int e = 0; e < 3; ++e) {
    const Point3f& p = m.positions[m.indices[3 * t + e]];
    out[e] = pose.apply({p[0], p[1], p[2]});
  }
  return out;
}

TEST(ProximityEngine, OverlappingBoxesListExactlyTheCrossingTrianglePairs) {
  const TriangleMesh a = cube("a", 1), b = cube("b", 1);
  const Pose pa{rotation({0, 0, 1}, 0.2), {0, 0, 0}}, pb{rotation({1, 2, 3}, 0.7), {1.3, 0.4, -0.2}};
  auto engine = engineFor({a, b});
  engine->setPose(0, pa);
  engine->setPose(1, pb);
  const PairProximity p = engine->query().pairs[0];
  std::set<std::pair<uint32_t, uint32_t>> expected;
  for (uint32_t i = 0; i < 12; ++i)
    for (uint32_t j = 0; j < 12; ++j)
      if (trianglesCross(worldTriangle(a, i, pa), worldTriangle(b, j, pb))) expected.insert({i, j});
  ASSERT_FALSE(expected.empty());
  EXPECT_TRUE(p.intersecting);
  EXPECT_EQ(p.distance_mm, 0);
  using PairSet = std::set<std::pair<uint32_t, uint32_t>>;
  EXPECT_EQ(PairSet(p.overlapping_triangles.begin(), p.overlapping_triangles.end()), expected);
  EXPECT_EQ(p.overlapping_triangles.size(), expected.size()) << "each pair once";
  // The point of contact shown lies on both triangles of the first crossing pair.
  const auto [ta, tb] = p.overlapping_triangles.front();
  for (const std::array<Vec3, 3>& t : {worldTriangle(a, ta, pa), worldTriangle(b, tb, pb)})
    EXPECT_LT(norm(closestPointOnTriangle(p.nearest_a, t[0], t[1], t[2]) - p.nearest_a), 1e-9);
  EXPECT_EQ(p.nearest_a, p.nearest_b);
}

TEST(ProximityEngine, TouchingFacesAreAtZeroDistance) {
  auto engine = engineFor({cube("a", 1), cube("b", 1)});
  engine->setPose(1, {kIdentity3, {2, 0.5, 0.25}});  // B's x = -1 face lies on A's x = 1 face
  const PairProximity p = engine->query().pairs[0];
  EXPECT_LT(p.distance_mm, 1e-9);
  EXPECT_NEAR(p.nearest_a[0], 1, 1e-9);
  EXPECT_NEAR(p.nearest_b[0], 1, 1e-9);
}

TEST(ProximityEngine, OneBoneInsideAnotherIsAnOverlapWithoutCrossings) {
  auto engine = engineFor({cube("outer", 2), cube("inner", 0.5f)});
  engine->setPose(1, {rotation({1, 1, 1}, 0.4), {0.2, -0.1, 0.3}});
  const PairProximity p = engine->query().pairs[0];
  EXPECT_FALSE(p.intersecting);
  EXPECT_TRUE(p.inside);
  EXPECT_TRUE(p.overlapping());
  EXPECT_TRUE(p.overlapping_triangles.empty());
  EXPECT_GT(p.distance_mm, 0.5);
}

TEST(ProximityEngine, BroadPhaseSkipsFarPairsAndToleranceFindsTheCloseOne) {
  std::vector<TriangleMesh> boxes;
  for (int i = 0; i < 12; ++i) boxes.push_back(cube("b" + std::to_string(i), 1));
  auto engine = engineFor(boxes);
  for (size_t i = 0; i < 12; ++i) engine->setPose(i, {kIdentity3, {10.0 * static_cast<double>(i), 0, 0}});
  engine->setPose(5, {kIdentity3, {42.3, 0, 0}});  // 0.3 mm from box 4, which spans 39..41
  const ProximityReport r = engine->query();
  EXPECT_EQ(r.pairs.size(), 66u);
  EXPECT_EQ(r.broad_phase_candidates, 0) << "no boxes overlap";
  EXPECT_EQ(engine->pairsCloserThan(0.5), (std::vector<std::pair<size_t, size_t>>{{4, 5}}));
  EXPECT_TRUE(engine->pairsCloserThan(0.2).empty());
  engine->setPose(5, {kIdentity3, {41.5, 0, 0}});
  EXPECT_EQ(engine->query().broad_phase_candidates, 1);
}

TEST(ProximityEngine, OnlyPairsOfMovedBonesAreComputedAgain) {
  auto engine = engineFor({cube("a", 1), cube("b", 1), cube("c", 1)});
  engine->setPose(1, {kIdentity3, {5, 0, 0}});
  engine->setPose(2, {kIdentity3, {0, 9, 0}});
  EXPECT_EQ(engine->query().pairs_computed, 3);
  EXPECT_EQ(engine->query().pairs_computed, 0);
  engine->setPose(2, {kIdentity3, {0, 7, 0}});
  const ProximityReport r = engine->query();
  EXPECT_EQ(r.pairs_computed, 2);                // (a, c) and (b, c)
  EXPECT_NEAR(r.pairs[0].distance_mm, 3, 1e-9);  // (a, b), reused
  EXPECT_NEAR(r.pairs[1].distance_mm, 5, 1e-9);  // (a, c), new
}

TEST(ProximityEngine, RefusesAnEmptyMesh) {
  TriangleMesh empty;
  empty.name = "nothing";
  auto engine = ProximityEngine::create({cube("a", 1), empty});
  ASSERT_FALSE(engine.ok());
  EXPECT_NE(engine.error().message.find("bone 'nothing'"), std::string::npos);
}

TEST(ProximityWorker, ReportsTheNewestPosesOffTheCallingThread) {
  ProximityWorker worker(engineFor({cube("a", 1), cube("b", 1)}));
  EXPECT_EQ(worker.latest(), nullptr);
  worker.submit({Pose{}, Pose{kIdentity3, {5, 0, 0}}});
  const uint64_t g = worker.submit({Pose{}, Pose{kIdentity3, {3.5, 0, 0}}});
  const auto report = worker.waitFor(g);
  ASSERT_NE(report, nullptr);
  EXPECT_EQ(report->generation, g);
  EXPECT_NEAR(report->report.pairs[0].distance_mm, 1.5, 1e-9);
  EXPECT_EQ(worker.latest()->generation, g);
}

TEST(ProximityWorker, BuildsItsEngineOnItsOwnThreadAndQueriesWhatWasSubmittedMeanwhile) {
  const std::vector<TriangleMesh> bones = {cube("a", 1), cube("b", 1)};
  ProximityWorker worker([&bones] { return ProximityEngine::create(bones); });
  const uint64_t g = worker.submit({Pose{}, Pose{kIdentity3, {4, 0, 0}}});  // perhaps before it is built
  const auto report = worker.waitFor(g);
  ASSERT_NE(report, nullptr);
  EXPECT_NEAR(report->report.pairs[0].distance_mm, 2, 1e-9);
  ASSERT_TRUE(worker.builtSeconds());
  EXPECT_GE(*worker.builtSeconds(), 0);
  EXPECT_FALSE(worker.failure());
}

TEST(ProximityWorker, AnEngineThatCannotBeBuiltSaysWhyAndWaitingEnds) {
  TriangleMesh empty;
  empty.name = "nothing";
  EXPECT_FALSE(ProximityEngine::checkMeshes({cube("a", 1), empty}));  // what the viewer refuses up front
  ProximityWorker worker([&empty] { return ProximityEngine::create({cube("a", 1), empty}); });
  EXPECT_EQ(worker.waitFor(worker.submit({Pose{}, Pose{}})), nullptr);  // returns: no report will come
  ASSERT_TRUE(worker.failure());
  EXPECT_NE(worker.failure()->message.find("bone 'nothing'"), std::string::npos);
  EXPECT_FALSE(worker.builtSeconds());
}

}  // namespace
}  // namespace osteon::collision
