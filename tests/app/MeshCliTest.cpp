// osteon mesh and osteon report as a user meets them, on a small phantom.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "CliRunner.h"
#include "common/TextFile.h"
#include "mesh/MeshFormats.h"
#include "support/TempDir.h"

namespace osteon {
namespace {

using test::CommandResult;
using test::osteon;

uint32_t stlTriangleCount(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  in.seekg(80);
  uint32_t n = 0;
  in.read(reinterpret_cast<char*>(&n), 4);
  return n;
}

TEST(MeshCli, OneFilePerBoneAndASceneInEachFormat) {
  test::TempDir dir;
  const std::string d = dir.path().string();
  ASSERT_EQ(osteon("phantom -q --size 128,128,60 -o " + d).exit_code, 0);
  CommandResult r = osteon("mesh " + d + "/knee-truth.seg.nrrd -o " + d + "/stl");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("watertight"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("NOT watertight"), std::string::npos) << r.output;
  uint32_t sum = 0;
  for (const char* bone : {"femur", "tibia", "fibula", "patella"}) {
    const std::filesystem::path p = dir.path() / "stl" / (std::string(bone) + ".stl");
    ASSERT_TRUE(std::filesystem::exists(p)) << p;
    EXPECT_EQ(std::filesystem::file_size(p), 84 + 50 * stlTriangleCount(p));
    sum += stlTriangleCount(p);
  }
  EXPECT_EQ(stlTriangleCount(dir.path() / "stl" / "bones.stl"), sum);

  for (const char* format : {"obj", "ply", "glb", "osgb", "osgt"}) {
    r = osteon("mesh " + d + "/knee-truth.seg.nrrd --labels femur,patella --format " + std::string(format) + " -o " +
               d + "/" + format);
    ASSERT_EQ(r.exit_code, 0) << format << ": " << r.output;
    EXPECT_TRUE(std::filesystem::exists(dir.path() / format / ("bones." + std::string(format)))) << format;
    EXPECT_FALSE(std::filesystem::exists(dir.path() / format / ("tibia." + std::string(format)))) << format;
  }
  auto obj = readTextFile(dir.path() / "obj" / "bones.obj");
  ASSERT_TRUE(obj.ok());
  EXPECT_NE(obj->find("o femur"), std::string::npos);
  auto mtl = readTextFile(dir.path() / "obj" / "bones.mtl");
  ASSERT_TRUE(mtl.ok());
  EXPECT_NE(mtl->find("newmtl patella"), std::string::npos);
  auto glb = readTextFile(dir.path() / "glb" / "bones.glb");
  ASSERT_TRUE(glb.ok());
  auto glb_bones = mesh::meshFormatNamed("glb")->read(*glb);  // read back: the same bones and triangles as the STLs
  ASSERT_TRUE(glb_bones) << glb_bones.error().message;
  ASSERT_EQ(glb_bones->size(), 2u);
  EXPECT_EQ((*glb_bones)[0].name, "femur");
  EXPECT_EQ((*glb_bones)[1].name, "patella");
  EXPECT_EQ((*glb_bones)[0].triangleCount(), stlTriangleCount(dir.path() / "stl" / "femur.stl"));
  EXPECT_EQ((*glb_bones)[1].triangleCount(), stlTriangleCount(dir.path() / "stl" / "patella.stl"));

  r = osteon("mesh " + d + "/knee-truth.seg.nrrd --labels ulna -o " + d + "/bad");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("no bone named 'ulna' (the labels are: femur, tibia, fibula, patella)"), std::string::npos)
      << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "bad" / "bones.stl"));
}

TEST(ReportCli, MarkdownAndJsonTable) {
  test::TempDir dir;
  const std::string d = dir.path().string();
  ASSERT_EQ(osteon("phantom -q --size 128,128,60 -o " + d).exit_code, 0);
  const CommandResult r =
      osteon("report " + d + "/knee.nrrd " + d + "/knee-truth.seg.nrrd -o " + d + "/r.md --json " + d + "/r.json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("| direct isosurfacing of the raw CT at 500 HU |"), std::string::npos) << r.output;
  auto json_text = readTextFile(dir.path() / "r.json");
  ASSERT_TRUE(json_text.ok());
  const nlohmann::json j = nlohmann::json::parse(*json_text);
  EXPECT_GT(j["direct"]["triangles"].get<int64_t>(), j["finished"]["triangles"].get<int64_t>());
  ASSERT_EQ(j["bones"].size(), 4u);
  for (const auto& b : j["bones"]) {
    EXPECT_TRUE(b["watertight"].get<bool>()) << b["name"];
    EXPECT_EQ(b["components"].get<int>(), 1) << b["name"];
  }
  auto md = readTextFile(dir.path() / "r.md");
  ASSERT_TRUE(md.ok());
  EXPECT_NE(md->find("| femur |"), std::string::npos);

  const CommandResult bad = osteon("report " + d + "/knee.nrrd " + d + "/knee.nrrd");
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
}

TEST(ReportCli, TruthLabelsGiveEachBonesDistanceToTheTruthSurface) {
  test::TempDir dir;
  const std::string d = dir.path().string();
  ASSERT_EQ(osteon("phantom -q --size 128,128,60 -o " + d).exit_code, 0);
  ASSERT_EQ(osteon("phantom -q --size 96,96,40 -o " + d + "/other").exit_code, 0);
  const CommandResult r = osteon("report " + d + "/knee.nrrd " + d + "/knee-truth.seg.nrrd --truth " + d +
                                 "/knee-truth.seg.nrrd --json " + d + "/r.json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("Finished meshes against the truth labels' surface"), std::string::npos) << r.output;
  auto json_text = readTextFile(dir.path() / "r.json");
  ASSERT_TRUE(json_text.ok());
  const nlohmann::json j = nlohmann::json::parse(*json_text);
  ASSERT_EQ(j["bones"].size(), 4u);
  const double half_voxel = 0.5 * 180.0 / 128;
  for (const auto& b : j["bones"]) {
    ASSERT_TRUE(b.contains("to_truth_mm")) << b["name"];
    EXPECT_GT(b["to_truth_mm"]["mean"].get<double>(), 0) << b["name"];  // smoothed: not on the staircase
    EXPECT_LT(b["to_truth_mm"]["mean"].get<double>(), half_voxel) << b["name"];
    EXPECT_LE(b["to_truth_mm"]["p95"].get<double>(), b["to_truth_mm"]["max"].get<double>()) << b["name"];
  }
  const CommandResult other =
      osteon("report " + d + "/knee.nrrd " + d + "/knee-truth.seg.nrrd --truth " + d + "/other/knee-truth.seg.nrrd");
  EXPECT_EQ(other.exit_code, 2) << other.output;
  EXPECT_NE(other.output.find("other/knee-truth.seg.nrrd: its grid is not that of"), std::string::npos) << other.output;
}

}  // namespace
}  // namespace osteon
