#include <gtest/gtest.h>

#include <cmath>

#include "formats/PlacementsFile.h"
#include "support/TempDir.h"

namespace osteon::formats {
namespace {

TEST(PlacementsFile, RoundTripKeepsEveryBonePoseExactly) {
  test::TempDir dir;
  BonePlacement femur{"femur", {axisAngleRotation({0.2, -1, 0.5}, 0.7), {1.25, -3e-7, 104.5}}};
  BonePlacement tibia{"tibia", {}};
  ASSERT_TRUE(writePlacements({femur, tibia}, dir / "knee.scene.json"));
  auto r = readPlacements(dir / "knee.scene.json");
  ASSERT_TRUE(r) << r.error().message;
  ASSERT_EQ(r->size(), 2u);
  EXPECT_EQ((*r)[0].name, "femur");
  EXPECT_EQ((*r)[0].pose.rotation, femur.pose.rotation);  // JSON keeps doubles to the last bit
  EXPECT_EQ((*r)[0].pose.translation_mm, femur.pose.translation_mm);
  EXPECT_EQ((*r)[1].pose.rotation, kIdentity3);
}

TEST(PlacementsFile, MissingRotationOrTranslationMeansNone) {
  auto r = parsePlacements(
      R"({"osteon_scene": 1, "bones": [{"name": "a", "translation_mm": [0, 0, -3]}, {"name": "b"}]})", "s.json");
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ((*r)[0].pose.rotation, kIdentity3);
  EXPECT_EQ((*r)[0].pose.translation_mm, (Vec3{0, 0, -3}));
  EXPECT_EQ((*r)[1].pose.translation_mm, (Vec3{0, 0, 0}));
}

TEST(PlacementsFile, BadFilesAreRefusedNamingTheFileAndTheBone) {
  const std::pair<const char*, const char*> cases[] = {
      {"{not json", "not valid JSON"},
      {R"({"bones": []})", "not an Osteon scene file"},
      {R"({"osteon_scene": 2, "bones": []})", "version 2"},
      {R"({"osteon_scene": 1, "units": "cm", "bones": []})", "units mm"},
      // Found after fuzzing: a frame that is not a string threw out of the reader.
      {R"({"osteon_scene": 1, "frame": 5, "bones": []})", "a value of the wrong type"},
      {R"({"osteon_scene": 1, "bones": [{"translation_mm": [0, 0, 0]}]})", "bone 1 has no name"},
      {R"({"osteon_scene": 1, "bones": [{"name": "a"}, {"name": "a"}]})", "'a' is placed twice"},
      {R"({"osteon_scene": 1, "bones": [{"name": "a", "rotation": [[1, 0, 0], [0, 1, 0]]}]})",
       "('a'): rotation is not 3 rows"},
      {R"({"osteon_scene": 1, "bones": [{"name": "a", "rotation": [[2, 0, 0], [0, 1, 0], [0, 0, 1]]}]})",
       "not a proper rotation"},
      {R"({"osteon_scene": 1, "bones": [{"name": "a", "rotation": [[-1, 0, 0], [0, 1, 0], [0, 0, 1]]}]})",
       "not a proper rotation"},  // a mirror
      {R"({"osteon_scene": 1, "bones": [{"name": "a", "translation_mm": [0, "x", 0]}]})",
       "translation_mm is not a list of three numbers"},
  };
  for (const auto& [text, why] : cases) {
    auto r = parsePlacements(text, "bad.scene.json");
    ASSERT_FALSE(r) << text;
    EXPECT_EQ(r.error().kind, ErrorKind::BadInput);
    EXPECT_NE(r.error().message.find("bad.scene.json"), std::string::npos) << r.error().message;
    EXPECT_NE(r.error().message.find(why), std::string::npos) << r.error().message;
  }
}

TEST(PlacementsFile, MeasurementsRoundTripBesideThePoses) {
  test::TempDir dir;
  const SceneFileContents saved{{{"femur", {kIdentity3, {1, 2, 3}}}},
                                {{"femur", "tibia", {1.5, -2, 30}, {0, 4.25, -8}, 38.5}}};
  ASSERT_TRUE(writeSceneFile(saved, dir / "m.scene.json"));
  auto read = readSceneFile(dir / "m.scene.json");
  ASSERT_TRUE(read) << read.error().message;
  ASSERT_EQ(read->measurements.size(), 1u);
  const PointMeasurement& m = read->measurements[0];
  EXPECT_EQ(m.from_bone, "femur");
  EXPECT_EQ(m.to_bone, "tibia");
  EXPECT_EQ(m.from_mm, (Vec3{1.5, -2, 30}));
  EXPECT_EQ(m.to_mm, (Vec3{0, 4.25, -8}));
  EXPECT_EQ(m.distance_mm, 38.5);
  EXPECT_EQ(read->bones[0].pose.translation_mm, (Vec3{1, 2, 3}));
  // A file without measurements (every file before them) reads as none.
  auto plain = parseSceneFile(formatPlacements(saved.bones), "plain.scene.json");
  ASSERT_TRUE(plain);
  EXPECT_TRUE(plain->measurements.empty());
  auto bad = parseSceneFile(
      R"({"osteon_scene": 1, "bones": [], "measurements": [{"from": {"bone": "femur", "at_mm": [1, 2]}, "to": {}}]})",
      "bad.scene.json");
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.error().message.find("bad.scene.json: measurement 1"), std::string::npos) << bad.error().message;
}

TEST(PlacementsFile, AMissingFileIsNamed) {
  auto r = readPlacements("/nonexistent/x.scene.json");
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("/nonexistent/x.scene.json"), std::string::npos);
}

}  // namespace
}  // namespace osteon::formats
