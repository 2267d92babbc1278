#pragma once
// The check that touching bones' meshes do not cross at rest, for the phantom's
// and the real CT's tests.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "collision/ProximityEngine.h"
#include "mesh/BoneMeshing.h"
#include "mesh/MeshMetrics.h"

namespace osteon::test {

// Every pair of bones as meshed: no crossing triangles, neither inside the other;
// each mesh closed, one piece, its volume within 1 % of its voxels'.
inline void expectNoCrossingAtRest(const LabelledVolume& labels, double ratio, const char* what) {
  mesh::BoneMeshParams params;
  params.simplification.target_ratio = ratio;
  auto bones = mesh::meshBones(labels, params);
  ASSERT_TRUE(bones) << bones.error().message;
  const std::vector<int64_t> counts = countLabels(labels.image);
  double least_change = 1e9, most_change = -1e9;
  for (size_t n = 0; n < bones->meshes.size(); ++n) {
    const mesh::MeshMetrics m = mesh::measure(bones->meshes[n]);
    const double voxel_ml =
        static_cast<double>(counts[bones->stats[n].label_value]) * labels.image.geometry.voxelVolumeMm3() / 1000;
    EXPECT_TRUE(m.watertight()) << what << " " << bones->meshes[n].name;
    EXPECT_EQ(m.components, 1) << what << " " << bones->meshes[n].name;
    EXPECT_NEAR(m.volume_ml, voxel_ml, 0.01 * voxel_ml) << what << " " << bones->meshes[n].name;
    least_change = std::min(least_change, 100 * (m.volume_ml / voxel_ml - 1));
    most_change = std::max(most_change, 100 * (m.volume_ml / voxel_ml - 1));
  }
  collision::ProximityOptions options;
  options.measure_penetration = false;
  auto engine = collision::ProximityEngine::create(bones->meshes, options);
  ASSERT_TRUE(engine);
  const collision::ProximityReport report = (*engine)->query();
  const collision::PairProximity* closest = nullptr;
  for (const collision::PairProximity& p : report.pairs) {
    const std::string pair = bones->meshes[p.a].name + " - " + bones->meshes[p.b].name;
    EXPECT_EQ(p.overlapping_triangles.size(), 0u) << what << " at " << ratio << ": " << pair;
    EXPECT_FALSE(p.overlapping()) << what << " at " << ratio << ": " << pair;
    if (!closest || p.distance_mm < closest->distance_mm) closest = &p;
  }
  if (closest)
    std::printf(
        "%s, %.0f %% of the triangles: %zu bones, closest %s - %s %.3f mm apart; volumes %+.2f … %+.2f %% "
        "of the voxels'\n",
        what, 100 * ratio, bones->meshes.size(), bones->meshes[closest->a].name.c_str(),
        bones->meshes[closest->b].name.c_str(), closest->distance_mm, least_change, most_change);
}

}  // namespace osteon::test
