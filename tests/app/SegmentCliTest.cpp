// osteon segment as a user meets it, on a small phantom. (What --auto gives on
// the real CT is checked on the same calls in tests/segmentation/
// RealCtVertebralBodiesTest.cpp, which segments that CT once for all its tests.)

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "CliRunner.h"
#include "formats/MarkupsJson.h"
#include "io/LabelVolumeIO.h"
#include "io/VolumeIO.h"
#include "support/TempDir.h"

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

// The first seed of the first bone in a seeds file, as --seed takes it ("X,Y,Z", LPS mm).
std::string firstSeedOf(const std::string& seeds_file) {
  auto seeds = formats::readSeeds(seeds_file);
  EXPECT_TRUE(seeds.ok() && !seeds->empty());
  if (!seeds || seeds->empty()) return "0,0,0";
  const Vec3 p = seeds->front().points_lps_mm.front();
  return std::to_string(p[0]) + "," + std::to_string(p[1]) + "," + std::to_string(p[2]);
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
  const std::string xyz = firstSeedOf(knee + "-seeds.mrk.json");
  const CommandResult r = osteon("segment " + knee + ".nrrd --seed thigh:" + xyz + " -o " + out);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  auto labels = io::readLabelVolume(out);
  ASSERT_TRUE(labels.ok()) << labels.error().message;
  ASSERT_EQ(labels->table.labels.size(), 1u);
  EXPECT_EQ(labels->table.labels[0].name, "thigh");
}

TEST(SegmentCli, TheThreeDMethodWritesTheOtherBonesWhenOneSeedFailsAndExitsFour) {
  test::TempDir dir;
  const std::string knee = writeSmallPhantom(dir);
  const std::string out = dir.path().string() + "/partly.seg.nrrd";
  const std::string xyz = firstSeedOf(knee + "-seeds-interior.mrk.json");
  // "air": a corner of the scan, far from any bone.
  const CommandResult r = osteon("--set segmentation.method=watershed segment " + knee + ".nrrd --seed femur:" + xyz +
                                 " --seed air:-89,-89,-52 -o " + out);
  EXPECT_EQ(r.exit_code, 4) << r.output;
  EXPECT_NE(r.output.find("bone 'air' FAILED"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("written without 1 bone(s)"), std::string::npos) << r.output;
  auto labels = io::readLabelVolume(out);
  ASSERT_TRUE(labels.ok()) << labels.error().message;
  ASSERT_EQ(labels->table.labels.size(), 2u);
  int64_t femur = 0, air = 0;
  for (uint8_t v : labels->image.voxels) femur += v == 1, air += v == 2;
  EXPECT_GT(femur, 50000) << "the femur is written";
  EXPECT_EQ(air, 0);
}

TEST(SegmentCli, ConfidenceWritesAPercentVolumeAndEachBonesScore) {
  test::TempDir dir;
  const std::string knee = writeSmallPhantom(dir);
  const std::string out = dir.path().string() + "/bones.seg.nrrd", conf = dir.path().string() + "/conf.nrrd";
  const CommandResult r = osteon("segment " + knee + ".nrrd --seeds " + knee + "-seeds-interior.mrk.json -o " + out +
                                 " --confidence " + conf);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  size_t scores = 0;
  for (size_t at = r.output.find("      confidence "); at != std::string::npos;
       at = r.output.find("      confidence ", at + 1))
    ++scores;
  EXPECT_EQ(scores, 4u) << "one score per bone:\n" << r.output;
  auto labels = io::readLabelVolume(out);
  ASSERT_TRUE(labels.ok()) << labels.error().message;
  for (const LabelInfo& bone : labels->table.labels) {  // and in the label file, as a segment tag
    const LabelTags& tags = labels->table.tags[bone.value];
    const auto tag =
        std::find_if(tags.begin(), tags.end(), [](const auto& t) { return t.first == "Osteon.Confidence"; });
    ASSERT_NE(tag, tags.end()) << bone.name;
    const double score = std::stod(tag->second);
    EXPECT_GT(score, 0.5) << bone.name;
    EXPECT_LE(score, 1.0) << bone.name;
    EXPECT_NE(r.output.find("      confidence " + tag->second), std::string::npos) << bone.name << ": " << tag->second;
  }
  auto percent = io::readCtVolume(conf);
  ASSERT_TRUE(percent.ok()) << percent.error().message;
  int64_t certain = 0, doubtful = 0;
  for (int16_t p : percent->volume.voxels) {
    ASSERT_GE(p, 0);
    ASSERT_LE(p, 100);
    certain += p == 100;
    doubtful += p < 100;
  }
  EXPECT_GT(certain, 10 * doubtful) << "the paper's outline sits at the local half-maximum, whatever the threshold";
  // --auto has no seeds to repeat the run from.
  const CommandResult bad = osteon("segment " + knee + ".nrrd --auto -o " + out + " --confidence " + conf);
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.output.find("--confidence needs seeds"), std::string::npos) << bad.output;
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
}  // namespace
}  // namespace osteon
