// osteon segment as a user meets it, on a small phantom and on the real CT (whose
// bones are then meshed by osteon report).

#include <gtest/gtest.h>

#include <filesystem>

#include <nlohmann/json.hpp>

#include "CliRunner.h"
#include "common/TextFile.h"
#include "formats/MarkupsJson.h"
#include "io/LabelVolumeIO.h"
#include "io/VolumeIO.h"
#include "support/SharedData.h"
#include "support/TempDir.h"
#include "support/VolumeChecks.h"

namespace osteon {
namespace {

using test::CommandResult;
using test::osteon;

// A small phantom (1 mm voxels) written into `dir`.
std::string writeSmallPhantom(const test::TempDir& dir) {
  const CommandResult r = osteon("phantom -q --size 180,180,106 -o " + dir.path().string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  return dir.path().string() + "/knee";
}

TEST(SegmentCli, SeedsFileGivesNamedBonesAndASummary) {
  test::TempDir dir;
  const std::string knee = writeSmallPhantom(dir);
  const std::string out = dir.path().string() + "/bones.seg.nrrd";
  const CommandResult r = osteon("segment " + knee + ".nrrd --seeds " + knee + "-seeds.mrk.json -o " + out);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* line : {"smoothing:", "contours and filling:", "femur", "tibia", "fibula", "patella", "mL"})
    EXPECT_NE(r.output.find(line), std::string::npos) << line << " missing from:\n" << r.output;
  auto labels = io::readLabelVolume(out);
  ASSERT_TRUE(labels.ok()) << labels.error().message;
  ASSERT_EQ(labels->table.labels.size(), 4u);
  EXPECT_EQ(labels->table.labels[0].name, "femur");
}

TEST(SegmentCli, SeedsOnTheCommandLine) {
  test::TempDir dir;
  const std::string knee = writeSmallPhantom(dir);
  const std::string out = dir.path().string() + "/one.nii.gz";
  // A femur seed from the phantom's own seeds file, given on the command line.
  auto seeds = formats::readSeeds(knee + "-seeds.mrk.json");
  ASSERT_TRUE(seeds.ok());
  const Vec3 p = seeds->front().points_lps_mm.front();
  const std::string xyz = std::to_string(p[0]) + "," + std::to_string(p[1]) + "," + std::to_string(p[2]);
  const CommandResult r = osteon("segment " + knee + ".nrrd --seed thigh:" + xyz + " -o " + out);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  auto labels = io::readLabelVolume(out);
  ASSERT_TRUE(labels.ok()) << labels.error().message;
  ASSERT_EQ(labels->table.labels.size(), 1u);
  EXPECT_EQ(labels->table.labels[0].name, "thigh");
}

TEST(SegmentCli, BadRequestsExitTwoWithOneLineAndNoOutput) {
  test::TempDir dir;
  const std::string knee = writeSmallPhantom(dir);
  const std::string out = dir.path().string() + "/x.seg.nrrd";
  const std::string ct = knee + ".nrrd";
  const struct {
    std::string args, message;
  } cases[] = {
      {"segment " + ct + " -o " + out, "give seeds with --seeds FILE or --seed NAME:X,Y,Z, or use --auto"},
      {"segment " + ct + " --auto --seeds " + knee + "-seeds.mrk.json -o " + out, "use only one of"},
      {"segment " + ct + " --seed tibia:1,2 -o " + out, "--seed 'tibia:1,2': expected NAME:X,Y,Z"},
      {"segment " + ct + " --seed tibia:0,0,900 -o " + out, "bone 'tibia': seed at (0.0, 0.0, 900.0) mm lies outside"},
      {"segment " + ct + " --seed air:0,-80,0 -o " + out,
       "bone 'air': its seed at (0.0, -80.0, 0.0) mm is not in or on a bone: -999 HU there"},
      {"segment " + ct + " --auto -o " + dir.path().string() + "/x.mha", "label volumes are written as .seg.nrrd"},
      {"segment " + ct + " --auto --set segmentation.propagation_window=4 -o " + out, "must be an odd number"},
      {"segment /nonexistent.nrrd --auto -o " + out, "/nonexistent.nrrd"},
  };
  for (const auto& c : cases) {
    const CommandResult r = osteon(c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args << "\n" << r.output;
    EXPECT_NE(r.output.find(c.message), std::string::npos) << c.args << "\n" << r.output;
    EXPECT_EQ(r.output.find("error:"), r.output.rfind("error:")) << "one error line: " << r.output;
    EXPECT_FALSE(std::filesystem::exists(out)) << c.args;
  }
}

// The real abdominal CT with automatic seeds: bones inside the patient, each one
// piece without cavities, spine and both iliac wings among them.
TEST(SegmentCli, RealCtAutomaticBones) {
  OSTEON_REQUIRE_REAL_CT(folder);
  test::TempDir dir;
  const std::string out = dir.path().string() + "/real.seg.nrrd";
  const CommandResult r = osteon("segment " + folder.string() + " --auto -o " + out);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("bone-1 "), std::string::npos) << r.output;
  auto labels = io::readLabelVolume(out);
  ASSERT_TRUE(labels.ok()) << labels.error().message;
  auto ct = io::readCtVolume(folder);
  ASSERT_TRUE(ct.ok());
  const CtVolume& hu = ct->volume;
  const LabelImage& image = labels->image;
  const VolumeGeometry& g = image.geometry;
  ASSERT_GE(labels->table.labels.size(), 3u);
  EXPECT_NE(r.output.find("bone-" + std::to_string(labels->table.labels.size()) + " "), std::string::npos);

  // The patient: the largest 6-connected 3D piece above -300 HU. The table and
  // its cushion are apart from it; every bone voxel must be in it.
  std::vector<bool> tissue(hu.voxels.size());
  for (size_t v = 0; v < tissue.size(); ++v) tissue[v] = hu.voxels[v] > -300;
  int32_t pieces = 0;
  const std::vector<int32_t> piece = test::labelComponents(g, tissue, pieces);
  std::vector<int64_t> piece_size(static_cast<size_t>(pieces) + 1, 0);
  for (int32_t p : piece) ++piece_size[static_cast<size_t>(p)];
  piece_size[0] = 0;
  const int32_t patient = static_cast<int32_t>(std::max_element(piece_size.begin(), piece_size.end()) - piece_size.begin());
  int64_t outside = 0;
  for (size_t v = 0; v < image.voxels.size(); ++v) outside += image.voxels[v] != 0 && piece[v] != patient;
  EXPECT_EQ(outside, 0);

  for (const LabelInfo& l : labels->table.labels) {
    const LabelImage crop = test::cropAroundLabel(image, l.value);
    EXPECT_EQ(test::countComponents(crop, [](uint8_t v) { return v == 1; }), 1) << l.name;
    EXPECT_EQ(test::countCavities(crop, 1), 0) << l.name;
  }

  // Spine near the midline (x = 0 mm) in the lumbar slices; iliac wings more
  // than 60 mm to each side in the lowest 25 slices (the pelvis).
  double spine_ml = 0, right_ilium_ml = 0, left_ilium_ml = 0;
  const double voxel_ml = g.voxelVolumeMm3() / 1000.0;
  for (int64_t k = 0; k < g.size[2]; ++k)
    for (int64_t j = 0; j < g.size[1]; ++j)
      for (int64_t i = 0; i < g.size[0]; ++i) {
        if (image.at(i, j, k) == 0) continue;
        const double x = g.indexToLps({static_cast<double>(i), static_cast<double>(j), static_cast<double>(k)})[0];
        if (k >= 30 && k <= 60 && std::abs(x) < 30) spine_ml += voxel_ml;
        if (k < 25 && x < -60) right_ilium_ml += voxel_ml;
        if (k < 25 && x > 60) left_ilium_ml += voxel_ml;
      }
  EXPECT_GT(spine_ml, 20.0);
  EXPECT_GT(right_ilium_ml, 20.0);
  EXPECT_GT(left_ilium_ml, 20.0);
  RecordProperty("spine_ml", std::to_string(spine_ml));

  // And its bones meshed: every one closed and in one piece; Table 1's figures kept.
  const std::string json = dir.path().string() + "/report.json";
  const CommandResult report = osteon("report " + folder.string() + " " + out + " --json " + json);
  ASSERT_EQ(report.exit_code, 0) << report.output;
  auto text = readTextFile(json);
  ASSERT_TRUE(text.ok());
  const nlohmann::json j = nlohmann::json::parse(*text);
  ASSERT_EQ(j["bones"].size(), labels->table.labels.size());
  for (const auto& b : j["bones"]) {
    EXPECT_TRUE(b["watertight"].get<bool>()) << b["name"];
    EXPECT_EQ(b["components"].get<int>(), 1) << b["name"];
  }
  // Fewer triangles than the direct isosurface at 500 HU, although the bones hold
  // more than it sees: the vertebral bodies and the ilia's dim parts, all below 500 HU.
  EXPECT_GT(j["finished"]["reduction_pct"].get<double>(), 40.0);
  RecordProperty("real_ct_reduction_pct", std::to_string(j["finished"]["reduction_pct"].get<double>()));
  RecordProperty("ilium_ml", std::to_string(right_ilium_ml) + "," + std::to_string(left_ilium_ml));
}

}  // namespace
}  // namespace osteon
