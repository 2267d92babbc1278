// Penetration depth and overlap volume against analytic cases: spheres and boxes
// pushed into each other by a known depth (depth within 0.05 mm, volume within
// 2 %), one inside another, and the signed distance field they are read from.
#include "collision/Penetration.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "collision/ProximityEngine.h"
#include "support/AnalyticMeshes.h"

namespace osteon::collision {
namespace {

constexpr double kDepthToleranceMm = 0.05;
constexpr double kVolumeTolerance = 0.02;

SolidBone solidOf(const TriangleMesh& m) {
  std::vector<Vec3> vertices;
  for (const Point3f& p : m.positions) vertices.push_back({p[0], p[1], p[2]});
  std::vector<Triangle> triangles;
  for (size_t t = 0; t < m.indices.size(); t += 3)
    triangles.push_back({m.indices[t], m.indices[t + 1], m.indices[t + 2]});
  return SolidBone(std::move(vertices), std::move(triangles));
}

// The volume both of two spheres of radius r hold when pushed `depth` into each other.
double lensVolumeMm3(double r, double depth) { return M_PI * (6 * r - depth) * depth * depth / 12; }

// The radius of the sphere with a closed mesh's volume: the polyhedral spheres lie
// a little inside their vertices' sphere, which matters for a lens 0.3 mm thick.
double volumeEquivalentRadius(const TriangleMesh& m) {
  double six_volume = 0;
  for (size_t t = 0; t < m.indices.size(); t += 3) {
    Vec3 p[3];
    for (int e = 0; e < 3; ++e) {
      const Point3f& q = m.positions[m.indices[t + static_cast<size_t>(e)]];
      p[e] = {q[0], q[1], q[2]};
    }
    six_volume += dot(p[0], cross(p[1], p[2]));
  }
  return std::cbrt(six_volume / 6 / (4.0 / 3 * M_PI));
}

PairProximity onlyPair(ProximityEngine& engine) {
  const ProximityReport report = engine.query();
  EXPECT_EQ(report.pairs.size(), 1u);
  return report.pairs.at(0);
}

std::unique_ptr<ProximityEngine> engineOf(const std::vector<TriangleMesh>& meshes) {
  auto engine = ProximityEngine::create(meshes);
  EXPECT_TRUE(engine.ok());
  return std::move(*engine);
}

TEST(SignedDistanceField, OfASphereIsTheDistanceToItsSurfaceNegativeInside) {
  const SolidBone sphere = solidOf(test::sphereMesh("s", 10, 5));  // 20,480 triangles, 0.33 mm edges
  const SignedDistanceField& field = sphere.distanceField();
  EXPECT_LT(field.spacingMm(), 0.3);
  const Vec3 directions[] = {{1, 0, 0}, {0, -1, 0}, {0.3, 0.5, -0.8}, {-0.6, 0.2, 0.7}};
  for (const Vec3& d : directions)
    for (double r : {1.5, 4.0, 6.0, 9.0, 9.8, 10.1, 10.3}) {  // the grid reaches two spacings beyond the box
      const Vec3 p = r * normalized(d);
      EXPECT_NEAR(field.at(p), r - 10, 0.02) << "at radius " << r;
    }
  // At the centre, where the distance has its kink, the nodes around it give it
  // to within a spacing.
  EXPECT_NEAR(field.at({0, 0, 0}), -10, field.spacingMm());
  EXPECT_GT(field.at({40, 0, 0}), 0) << "beyond the grid: outside";
}

TEST(SignedDistanceField, OfABoxOfTwelveTrianglesIsExactDeepInsideAndAtItsCorners) {
  const SolidBone box = solidOf(test::cubeMesh("b", 5));  // faces far larger than the grid's spacing
  const SignedDistanceField& field = box.distanceField();
  EXPECT_NEAR(field.at({3, -1, 0.5}), -2, 0.01);
  EXPECT_NEAR(field.at({-1, 4.2, 2}), -0.8, 0.01);
  EXPECT_NEAR(field.at({5.1, 5.1, 5.1}), std::sqrt(3 * 0.01), 0.02);  // curved about the corner: interpolated
  EXPECT_NEAR(field.at({0, 0, 5.15}), 0.15, 0.01);
  EXPECT_NEAR(field.at({0, 0, 0}), -5, field.spacingMm());  // the kink where all faces are nearest
  EXPECT_GT(field.at({0, 0, 7}), 0);                        // beyond the grid
}

TEST(Penetration, TwoSpheresPushedTogetherByAKnownDepth) {
  const TriangleMesh a = test::sphereMesh("a", 10, 5), b = test::sphereMesh("b", 10, 5);
  auto engine = engineOf({a, b});
  // b turned and both placed anywhere: the result is the same in every frame.
  const Pose world{axisAngleRotation({0.2, -1, 0.4}, 0.9), {31, -7, 120}};
  const Vec3 line = normalized({1, 2, -0.5});
  const double radius = volumeEquivalentRadius(a);
  ASSERT_NEAR(radius, 10, 0.01);
  for (double depth : {0.3, 1.5, 4.0}) {
    engine->setPose(0, world);
    engine->setPose(1, world * Pose{axisAngleRotation({1, 1, 0}, 2.1), (20 - depth) * line});
    const PairProximity p = onlyPair(*engine);
    ASSERT_TRUE(p.intersecting) << depth;
    EXPECT_NEAR(p.penetration_mm, depth, kDepthToleranceMm);
    // The deepest point lies on the line between the centres, at one sphere's surface.
    const Vec3 on_a = world.apply(10 * line), on_b = world.apply((10 - depth) * line);
    EXPECT_LT(std::min(norm(p.deepest_point - on_a), norm(p.deepest_point - on_b)), 0.5) << depth;
    const double lens = lensVolumeMm3(radius, depth - 2 * (10 - radius));
    EXPECT_NEAR(p.overlap_ml * 1000, lens, kVolumeTolerance * lens) << depth;
    std::printf("spheres %.1f mm into each other: depth %.4f mm, volume %.3f mm3 (lens %.3f, %+.2f %%)\n", depth,
                p.penetration_mm, p.overlap_ml * 1000, lens, 100 * (p.overlap_ml * 1000 / lens - 1));
  }
  engine->setPose(1, world * Pose{kIdentity3, 20.5 * line});  // apart again
  const PairProximity apart = onlyPair(*engine);
  EXPECT_FALSE(apart.overlapping());
  EXPECT_EQ(apart.penetration_mm, 0);
  EXPECT_EQ(apart.overlap_ml, 0);
}

TEST(Penetration, ABoxPushedIntoALargerBoxByAKnownDepth) {
  // A 10 mm cube of 12 triangles pushed into the face of a 30 mm cube: the part
  // of each inside the other, a box, is `depth` deep on either's face.
  auto engine = engineOf({test::cubeMesh("small", 5), test::cubeMesh("large", 15)});
  for (double depth : {0.5, 2.0}) {
    engine->setPose(0, Pose{kIdentity3, {-20 + depth, 1.5, -2}});
    const PairProximity p = onlyPair(*engine);
    ASSERT_TRUE(p.intersecting) << depth;
    EXPECT_NEAR(p.penetration_mm, depth, kDepthToleranceMm);
    const double x = p.deepest_point[0];
    EXPECT_NEAR(p.deepest_on_a ? x : x + depth, -15 + depth,
                kDepthToleranceMm);  // on the small cube's +x face, or the large one's -x
    const double expected_mm3 = 10 * 10 * depth;
    EXPECT_NEAR(p.overlap_ml * 1000, expected_mm3, kVolumeTolerance * expected_mm3) << depth;
    std::printf("box %.1f mm into a box: depth %.4f mm, volume %.3f mm3 (%+.2f %%)\n", depth, p.penetration_mm,
                p.overlap_ml * 1000, 100 * (p.overlap_ml * 1000 / expected_mm3 - 1));
  }
}

TEST(Penetration, AMeshWoundInsideOutGivesTheSameVolume) {
  TriangleMesh large = test::cubeMesh("large", 15);
  for (size_t t = 0; t < large.indices.size(); t += 3) std::swap(large.indices[t + 1], large.indices[t + 2]);
  auto engine = engineOf({test::cubeMesh("small", 5), large});
  engine->setPose(0, Pose{kIdentity3, {-19, 1.5, -2}});
  const PairProximity p = onlyPair(*engine);
  EXPECT_NEAR(p.penetration_mm, 1, kDepthToleranceMm);
  EXPECT_NEAR(p.overlap_ml * 1000, 100, kVolumeTolerance * 100);
}

TEST(Penetration, OneSphereWhollyInsideAnother) {
  auto engine = engineOf({test::sphereMesh("outer", 10, 5), test::sphereMesh("inner", 3, 4)});
  engine->setPose(1, Pose{kIdentity3, {5, 0, 0}});
  const PairProximity p = onlyPair(*engine);
  ASSERT_TRUE(p.inside);
  // The inner surface's point nearest the outer centre, (2, 0, 0), lies 8 mm deep.
  EXPECT_NEAR(p.penetration_mm, 8, kDepthToleranceMm);
  EXPECT_FALSE(p.deepest_on_a);
  EXPECT_LT(norm(p.deepest_point - Vec3{2, 0, 0}), 0.3);
  const double inner_mm3 = 4.0 / 3 * M_PI * 27;
  EXPECT_NEAR(p.overlap_ml * 1000, inner_mm3, kVolumeTolerance * inner_mm3);
  std::printf("sphere inside a sphere: depth %.4f mm, volume %.3f mm3 (%+.2f %%)\n", p.penetration_mm,
              p.overlap_ml * 1000, 100 * (p.overlap_ml * 1000 / inner_mm3 - 1));
}

TEST(Penetration, NothingCrossingAndNothingInsideMeasuresNothing) {
  const SolidBone a = solidOf(test::cubeMesh("a", 1)), b = solidOf(test::cubeMesh("b", 1));
  const Penetration p = measurePenetration(a, Pose{}, b, Pose{kIdentity3, {5, 0, 0}}, {}, false, false);
  EXPECT_EQ(p.depth_mm, 0);
  EXPECT_EQ(p.overlap_ml, 0);
}

}  // namespace
}  // namespace osteon::collision
