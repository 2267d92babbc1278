// The osgdb_bones plugin for osgviewer and osgconv: its options, and the same
// meshes through it as `osteon view` makes without it.
#include <gtest/gtest.h>

#include <osgDB/Registry>

#include "BoneOptions.h"
#include "ViewerInput.h"
#include "io/LabelVolumeIO.h"
#include "osgkit/NodeMeshes.h"
#include "phantom/KneePhantom.h"
#include "support/TempDir.h"

namespace osteon::bonesplugin {
namespace {

TEST(BoneOptions, RoundTrip) {
  mesh::BoneMeshParams p;
  p.smoothing.method = mesh::SmoothingMethod::Laplacian;
  p.smoothing.iterations = 7;
  p.simplification = {0.35, 0.25};
  p.labels = {"femur", "tibia"};
  auto back = parseBoneOptions(formatBoneOptions(p));
  ASSERT_TRUE(back) << back.error().message;
  EXPECT_EQ(back->smoothing.method, p.smoothing.method);
  EXPECT_EQ(back->smoothing.iterations, 7);
  EXPECT_DOUBLE_EQ(back->simplification.target_ratio, 0.35);
  EXPECT_DOUBLE_EQ(back->simplification.max_error_mm, 0.25);
  EXPECT_EQ(back->labels, p.labels);
}

TEST(BoneOptions, ABadOptionIsNamed) {
  auto bad = parseBoneOptions("smooth=wobbly");
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.error().message.find("smooth"), std::string::npos) << bad.error().message;
  EXPECT_FALSE(parseBoneOptions("simplify=2"));
  EXPECT_FALSE(parseBoneOptions("colour=red"));
}

// The phantom's truth labels at a quarter of the resolution, through the plugin
// (osgDB, the option string, the OSG graph and back) and through `osteon view`'s
// own route: the same bones, vertex for vertex.
TEST(BonesPlugin, GivesTheSameMeshesAsTheViewersOwnRoute) {
  phantom::PhantomParams small;
  small.size = {128, 128, 40};
  auto knee = phantom::makeKneePhantom(small);
  ASSERT_TRUE(knee.ok());
  test::TempDir dir;
  const std::filesystem::path labels = dir / "knee-truth.seg.nrrd";
  ASSERT_TRUE(io::writeLabelVolume(knee->truth, labels));
  mesh::BoneMeshParams params;
  params.simplification.target_ratio = 0.5;

  auto direct = viewer::loadViewerBones(labels, params);
  ASSERT_TRUE(direct) << direct.error().message;

  osgDB::FilePathList& paths = osgDB::Registry::instance()->getLibraryFilePathList();
  paths.push_front(OSTEON_OSG_PLUGIN_PARENT);
  osg::ref_ptr<osgDB::Options> options = new osgDB::Options(formatBoneOptions(params));
  auto read = osgDB::Registry::instance()->readNode(labels.string() + ".bones", options.get());
  ASSERT_TRUE(read.validNode()) << read.message();
  const std::vector<TriangleMesh> via_plugin = osgkit::meshesOfBoneGraph(*read.getNode());

  ASSERT_EQ(via_plugin.size(), 4u);
  ASSERT_EQ(direct->size(), via_plugin.size());
  for (size_t b = 0; b < via_plugin.size(); ++b) {
    const TriangleMesh &mine = (*direct)[b], &theirs = via_plugin[b];
    EXPECT_EQ(mine.name, theirs.name);
    EXPECT_GT(mine.triangleCount(), 100u) << mine.name;
    EXPECT_EQ(mine.indices, theirs.indices) << mine.name;
    EXPECT_EQ(mine.positions, theirs.positions) << mine.name;
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(mine.color[c], theirs.color[c], 1e-6) << mine.name;
  }
}

}  // namespace
}  // namespace osteon::bonesplugin
