// The 3D view's meshes made on a worker: requests fold into the newest, and
// what take() hands over is the meshes of the labels last asked for.
#include <chrono>
#include <thread>

#include <gtest/gtest.h>

#include "BackgroundMesher.h"
#include "mesh/MeshMetrics.h"
#include "support/SmallKnee.h"

namespace osteon::studio_app {
namespace {

// A small phantom: its bones mesh in a fraction of a second.
const phantom::KneePhantom& tinyKnee() { return test::smallKnee({96, 96, 64}); }

// What the mesher hands over next, waiting for it up to two minutes.
std::optional<Expected<std::vector<TriangleMesh>>> next(BackgroundMesher& mesher) {
  const auto start = std::chrono::steady_clock::now();
  while (std::chrono::steady_clock::now() - start < std::chrono::minutes(2)) {
    if (auto made = mesher.take()) return made;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return std::nullopt;
}

TEST(BackgroundMesher, MeshesEveryBoneOffTheCallersThreadAndHandsOverTheNewestLabels) {
  const LabelledVolume& all = tinyKnee().truth;
  LabelledVolume fewer = all;  // the last bone's voxels erased, and the bone with them
  const uint8_t last = fewer.table.labels.back().value;
  for (uint8_t& v : fewer.image.voxels)
    if (v == last) v = 0;
  fewer.table.labels.pop_back();

  BackgroundMesher mesher(all.image.geometry);
  EXPECT_FALSE(mesher.take());
  mesher.request(all);
  mesher.request(fewer);  // while the first is meshed, or before: the newest is what counts
  EXPECT_TRUE(mesher.busy());
  auto made = next(mesher);
  ASSERT_TRUE(made);
  ASSERT_TRUE(*made) << made->error().message;
  if ((*made)->size() == all.table.labels.size()) {  // the first was done before the second came
    made = next(mesher);
    ASSERT_TRUE(made && *made);
  }
  ASSERT_EQ((*made)->size(), fewer.table.labels.size());
  for (const TriangleMesh& bone : **made) EXPECT_TRUE(mesh::edgeTopology(bone.indices).watertight());
  EXPECT_FALSE(mesher.busy());
  EXPECT_FALSE(mesher.take());  // handed over once

  mesher.request(LabelledVolume{LabelImage(all.image.geometry, 0), {}});  // no bones: no meshes
  made = next(mesher);
  ASSERT_TRUE(made && *made);
  EXPECT_TRUE((*made)->empty());
}

}  // namespace
}  // namespace osteon::studio_app
