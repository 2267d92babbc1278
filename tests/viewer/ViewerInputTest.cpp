// What `osteon view` loads: label volumes read and meshed directly, folders of
// mesh files through osgDB's readers.
#include <gtest/gtest.h>

#include <filesystem>

#include "ViewerInput.h"
#include "ViewerRun.h"
#include "io/LabelVolumeIO.h"
#include "mesh/MeshExport.h"
#include "mesh/MeshMetrics.h"
#include "support/AnalyticMeshes.h"
#include "support/LabelBlocks.h"
#include "support/TempDir.h"

namespace osteon::viewer {
namespace {

TEST(ViewerInput, ALabelVolumeIsReadAndMeshedWithoutAPlugin) {
  test::TempDir dir;
  ASSERT_TRUE(io::writeLabelVolume(test::twoLabelBlocks(), dir / "blocks.seg.nrrd"));
  auto bones = loadViewerBones(dir / "blocks.seg.nrrd", mesh::BoneMeshParams{});
  ASSERT_TRUE(bones) << bones.error().message;
  ASSERT_EQ(bones->size(), 2u);
  EXPECT_EQ((*bones)[0].name, "left");
  EXPECT_EQ((*bones)[1].name, "right");
  EXPECT_NEAR((*bones)[1].color[0], 0.435, 1e-6);
  for (const TriangleMesh& b : *bones) {
    const mesh::MeshMetrics m = mesh::measure(b);
    EXPECT_TRUE(m.watertight()) << b.name;
    EXPECT_NEAR(m.volume_ml, 8.0, 0.4) << b.name;  // 20 mm cubes, corners rounded by smoothing
  }
}

TEST(ViewerInput, AFolderGivesOneBonePerMeshFileNamedByTheFile) {
  test::TempDir dir;
  TriangleMesh red = test::cubeMesh("ignored", 5, {20, 0, 0});
  red.color = {1, 0, 0};
  ASSERT_TRUE(mesh::writeMeshes({test::cubeMesh("x", 5)}, dir / "alpha.stl"));
  ASSERT_TRUE(mesh::writeMeshes({red}, dir / "beta.ply"));
  ASSERT_TRUE(mesh::writeMeshes({test::cubeMesh("x", 9)}, dir / "beta.stl"));        // beta again: the PLY wins
  ASSERT_TRUE(mesh::writeMeshes({test::cubeMesh("x", 5), red}, dir / "bones.stl"));  // the all-in-one file: skipped
  TriangleMesh green = test::cubeMesh("ignored", 5, {-20, 0, 0});
  green.color = {0, 1, 0};
  ASSERT_TRUE(mesh::writeMeshes({green}, dir / "gamma.glb"));  // osgDB has no glTF reader: Osteon's reads it
  ASSERT_TRUE(mesh::writeMeshes({test::cubeMesh("x", 9)}, dir / "gamma.obj"));  // gamma again: the glTF wins
  test::writeBytes(dir / "notes.txt", "not a mesh");
  auto bones = loadViewerBones(dir.path(), mesh::BoneMeshParams{});
  ASSERT_TRUE(bones) << bones.error().message;
  ASSERT_EQ(bones->size(), 3u);
  EXPECT_EQ((*bones)[0].name, "alpha");
  EXPECT_EQ((*bones)[1].name, "beta");
  EXPECT_EQ((*bones)[2].name, "gamma");
  for (const TriangleMesh& b : *bones) {
    EXPECT_EQ(b.triangleCount(), 12u) << b.name;
    EXPECT_EQ(b.positions.size(), 8u) << b.name;  // STL's per-triangle vertices welded
    EXPECT_TRUE(mesh::measure(b).watertight()) << b.name;
    EXPECT_NEAR(mesh::measure(b).volume_ml, 1.0, 1e-6) << b.name;
  }
  EXPECT_EQ((*bones)[1].color, (Rgb{1, 0, 0}));        // PLY brings its colour
  EXPECT_EQ((*bones)[2].color, (Rgb{0, 1, 0}));        // glTF too
  EXPECT_EQ((*bones)[0].color, defaultLabelColor(0));  // STL has none: the palette's
}

TEST(ViewerInput, BadInputsAreRefusedNamingTheFile) {
  test::TempDir dir;
  std::filesystem::create_directories(dir / "empty");
  std::filesystem::create_directories(dir / "corrupt");
  test::writeBytes(dir / "corrupt" / "femur.stl", std::string("solid femur\n  facet normal 0 0 1\n    outer lo"));
  test::writeBytes(dir / "broken.seg.nrrd", "NRRD0004\ntype: what\n");
  const std::pair<std::filesystem::path, std::string> cases[] = {
      {dir / "missing.seg.nrrd", "no such file or folder"},
      {dir / "empty", "holds no mesh files"},
      {dir / "corrupt", "femur.stl"},
      {dir / "broken.seg.nrrd", "broken.seg.nrrd"},
  };
  for (const auto& [path, why] : cases) {
    auto bones = loadViewerBones(path, mesh::BoneMeshParams{});
    ASSERT_FALSE(bones) << path;
    EXPECT_EQ(bones.error().kind, ErrorKind::BadInput) << path;
    EXPECT_NE(bones.error().message.find(why), std::string::npos) << bones.error().message;
  }
}

// One folder per bad file: each is refused naming the file and what is wrong,
// before osgDB's reader turns it into a piece of bone.
TEST(ViewerInput, BrokenMeshFilesInAFolderAreRefusedEachNamed) {
  test::TempDir dir;
  const std::filesystem::path good = dir / "good.stl";
  ASSERT_TRUE(mesh::writeMeshes({test::cubeMesh("x", 5)}, good));
  const std::string stl = test::readBytes(good);
  const std::pair<std::string, std::string> cases[] = {
      {"truncated.stl", "truncated binary STL: its header says 12 triangles"},
      {"empty.stl", "ASCII STL: holds no triangles"},
      {"faces.obj", "a face names vertex 9, the file has 3"},
      {"cut.ply", "truncated"},
  };
  test::writeBytes(dir / "truncated.stl", stl.substr(0, 84 + 50 * 5 + 20));
  test::writeBytes(dir / "empty.stl", "solid femur\nendsolid femur\n");
  test::writeBytes(dir / "faces.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n");
  ASSERT_TRUE(mesh::writeMeshes({test::cubeMesh("x", 5)}, dir / "whole.ply"));
  test::writeBytes(dir / "cut.ply", test::readBytes(dir / "whole.ply").substr(0, 300));
  for (const auto& [file, why] : cases) {
    const std::filesystem::path folder = dir / ("only-" + file);
    std::filesystem::create_directories(folder);
    std::filesystem::copy_file(good, folder / "tibia.stl");
    std::filesystem::copy_file(dir / file, folder / file);
    auto bones = loadViewerBones(folder, mesh::BoneMeshParams{});
    ASSERT_FALSE(bones) << file;
    EXPECT_EQ(bones.error().kind, ErrorKind::BadInput);
    EXPECT_EQ(bones.error().message.find((folder / file).string() + ": "), 0u) << bones.error().message;
    EXPECT_NE(bones.error().message.find(why), std::string::npos) << bones.error().message;
  }
}

TEST(ViewerInput, AnOpenSurfaceIsShownWithAWarningThatDistancesAssumeClosedOnes) {
  test::TempDir dir;
  TriangleMesh open = test::cubeMesh("x", 5);
  open.indices.resize(open.indices.size() - 3);
  ASSERT_TRUE(mesh::writeMeshes({open}, dir / "patella.obj"));
  ASSERT_TRUE(mesh::writeMeshes({test::cubeMesh("x", 5, {20, 0, 0})}, dir / "femur.obj"));
  std::vector<std::string> warnings;
  auto bones = loadViewerBones(dir.path(), mesh::BoneMeshParams{}, &warnings);
  ASSERT_TRUE(bones) << bones.error().message;
  EXPECT_EQ(bones->size(), 2u);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_EQ(warnings[0].find((dir / "patella.obj").string() + ": the surface is not closed (3 open edges"), 0u)
      << warnings[0];
}

TEST(ViewerInput, UnsavedMovesOfAClosedWindowAreKeptBesideThePlacementsFile) {
  EXPECT_EQ(autosavePlacementsFile("/data/knee-bones.scene.json"), "/data/knee-bones.autosave.scene.json");
  EXPECT_EQ(autosavePlacementsFile("plan.json"), "plan.json.autosave.scene.json");
}

TEST(ViewerInput, CtrlSSavesBesideTheInputNamedAsIt) {
  test::TempDir dir;
  std::filesystem::create_directories(dir / "meshes");
  EXPECT_EQ(defaultPlacementsFile(dir / "knee-bones.seg.nrrd"), dir / "knee-bones.scene.json");
  EXPECT_EQ(defaultPlacementsFile(dir / "meshes"), dir / "meshes.scene.json");  // beside the folder, not in it
  EXPECT_EQ(defaultPlacementsFile((dir / "meshes").string() + "/"), dir / "meshes.scene.json");
}

}  // namespace
}  // namespace osteon::viewer
