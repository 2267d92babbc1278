// The fuzzers' seeds (fuzz/seeds/TARGET/) are valid files of their formats, read
// by the same functions the fuzz targets call: a fuzzer that starts from a broken
// seed explores the error paths only.
#include <gtest/gtest.h>

#include <filesystem>

#include "VolumeSeeds.h"
#include "common/TextFile.h"
#include "detail/DicomIntegrity.h"
#include "detail/PayloadChecks.h"
#include "device/TrackerPackets.h"
#include "formats/DisplayConfigFile.h"
#include "formats/MarkupsJson.h"
#include "formats/PlacementsFile.h"
#include "formats/SceneScript.h"
#include "formats/StudioScript.h"
#include "formats/TimelineFile.h"
#include "mesh/MeshFileCheck.h"
#include "support/TempDir.h"

namespace osteon {
namespace {

const std::filesystem::path kSeeds = OSTEON_FUZZ_SEEDS;

std::vector<std::filesystem::path> seedsOf(const std::string& target) {
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(kSeeds / target)) files.push_back(entry.path());
  EXPECT_FALSE(files.empty()) << target;
  return files;
}

std::string bytesOf(const std::filesystem::path& file) {
  auto bytes = readTextFile(file);
  EXPECT_TRUE(bytes) << bytes.error().message;
  return bytes ? *bytes : "";
}

TEST(FuzzSeeds, TrackerDatagramsParse) {
  for (const auto& f : seedsOf("dtrack_packet")) {
    auto frame = device::parseDTrackPacket(bytesOf(f));
    ASSERT_TRUE(frame) << f << ": " << frame.error().message;
    EXPECT_TRUE(frame->bad_lines.empty()) << f;
    EXPECT_FALSE(frame->flysticks.empty()) << f;
  }
  for (const auto& f : seedsOf("opentrack_packet")) {
    const std::string b = bytesOf(f);
    EXPECT_TRUE(device::parseOpentrackPacket(reinterpret_cast<const uint8_t*>(b.data()), b.size())) << f;
  }
}

TEST(FuzzSeeds, MeshFilesPassTheirChecks) {
  for (const mesh::MeshFileFormat& format : mesh::meshFileFormats()) {
    const auto seeds = seedsOf(std::string("mesh_") + format.name);
    EXPECT_FALSE(seeds.empty()) << format.name << ": fuzz/seeds/mesh_" << format.name << "/ has no seed";
    for (const auto& f : seeds) {
      auto facts = format.check(bytesOf(f));
      ASSERT_TRUE(facts) << f << ": " << facts.error().message;
      EXPECT_GE(facts->triangles, 2u) << f;
    }
  }
}

TEST(FuzzSeeds, TextFormatsRead) {
  for (const auto& f : seedsOf("markups_json")) EXPECT_TRUE(formats::parseSeeds(bytesOf(f), f.string())) << f;
  for (const auto& f : seedsOf("placements_json")) EXPECT_TRUE(formats::parsePlacements(bytesOf(f), f.string())) << f;
  for (const auto& f : seedsOf("timeline_json")) EXPECT_TRUE(formats::parseTimeline(bytesOf(f), f.string())) << f;
  for (const auto& f : seedsOf("display_config_yaml")) {
    auto config = formats::parseDisplayConfig(bytesOf(f), f.string(), f.parent_path());
    EXPECT_TRUE(config) << config.error().message;
  }
  for (const auto& f : seedsOf("scene_script_yaml")) {
    auto script = formats::parseSceneScript(bytesOf(f), f);
    EXPECT_TRUE(script) << script.error().message;
  }
  for (const auto& f : seedsOf("studio_script_json")) {
    const std::string text = bytesOf(f);
    EXPECT_TRUE(formats::parseStudioScript(text, f.string()) || formats::parseStudioSession(text, f.string())) << f;
  }
}

TEST(FuzzSeeds, VolumeFilesPassTheChecksBeforeItkAndGdcm) {
  test::TempDir made;
  fuzz::writeVolumeSeeds(made.path());
  const auto seedsOf = [&](const std::string& target) {
    std::vector<std::filesystem::path> files;
    for (const auto& entry : std::filesystem::directory_iterator(made / target)) files.push_back(entry.path());
    EXPECT_FALSE(files.empty()) << target;
    return files;
  };
  for (const auto& f : seedsOf("dicom_probe")) {
    auto probe = io::probeDicomFile(f);
    ASSERT_TRUE(probe) << probe.error().message;
    EXPECT_EQ(*probe, io::DicomProbe::WellFormed) << f;
  }
  for (const auto& f : seedsOf("nifti_check")) EXPECT_TRUE(io::checkNiftiFile(f)) << f;
  for (const auto& f : seedsOf("metaimage_check")) EXPECT_TRUE(io::checkMetaImageFile(f)) << f;
}

}  // namespace
}  // namespace osteon
