#include <gtest/gtest.h>

#include "formats/MarkupsJson.h"
#include "support/TempDir.h"

namespace osteon::formats {
namespace {

TEST(MarkupsJson, RoundTripKeepsBonesPointsAndColours) {
  test::TempDir dir;
  const std::vector<BoneSeeds> seeds = {{"femur", {{1.5, -2, 30}, {4, 5, 6}}, Rgb{0.9, 0.8, 0.5}},
                                        {"tibia", {{-7.25, 8, -9}}, std::nullopt}};
  ASSERT_TRUE(writeSeeds(seeds, dir / "seeds.mrk.json"));
  auto r = readSeeds(dir / "seeds.mrk.json");
  ASSERT_TRUE(r) << r.error().message;
  ASSERT_EQ(r->size(), 2u);
  EXPECT_EQ((*r)[0].name, "femur");
  EXPECT_EQ((*r)[0].points_lps_mm, seeds[0].points_lps_mm);
  ASSERT_TRUE((*r)[0].color);
  EXPECT_DOUBLE_EQ((*(*r)[0].color)[1], 0.8);
  EXPECT_EQ((*r)[1].points_lps_mm, seeds[1].points_lps_mm);
  EXPECT_FALSE((*r)[1].color);
}

TEST(MarkupsJson, WritesWhatThreeDSlicerExpects) {
  const std::string text = formatSeeds({{"femur", {{1, 2, 3}}, std::nullopt}});
  for (const char* s : {"\"@schema\"", "markups-schema-v1.0.3.json", "\"type\": \"Fiducial\"",
                        "\"coordinateSystem\": \"LPS\"", "\"controlPoints\"", "\"positionStatus\": \"defined\""})
    EXPECT_NE(text.find(s), std::string::npos) << s;
}

TEST(MarkupsJson, SeedStatesRoundTripInThePointsDescriptions) {
  const std::vector<BoneSeeds> seeds = {
      {"femur", {{1, 2, 3}}, std::nullopt, {}},
      {"candidates", {{4, 5, 6}, {7, 8, 9}}, std::nullopt, {SeedState::Candidate, SeedState::Candidate}},
      {"discarded", {{0, 0, 1}}, std::nullopt, {SeedState::Discarded}}};
  const std::string text = formatSeeds(seeds);
  EXPECT_NE(text.find("\"description\": \"osteon:candidate\""), std::string::npos);
  EXPECT_NE(text.find("\"visibility\": false"), std::string::npos);  // the discarded one is hidden in Slicer
  auto r = parseSeeds(text, "states.mrk.json");
  ASSERT_TRUE(r) << r.error().message;
  ASSERT_EQ(r->size(), 3u);
  EXPECT_TRUE((*r)[0].states.empty());  // all accepted: as a file without states
  EXPECT_EQ((*r)[1].states, (std::vector<SeedState>{SeedState::Candidate, SeedState::Candidate}));
  EXPECT_EQ((*r)[2].states, (std::vector<SeedState>{SeedState::Discarded}));
  EXPECT_EQ(acceptedSeeds(*r).size(), 1u);  // only femur's seed grows a bone
}

TEST(MarkupsJson, RasPointsAreConvertedToLps) {
  auto r = parseSeeds(R"({"markups":[{"type":"Fiducial","coordinateSystem":"RAS","name":"patella",
                        "controlPoints":[{"position":[10.0, -20.0, 30.0]}]}]})",
                      "ras.mrk.json");
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ((*r)[0].points_lps_mm[0], (Vec3{-10.0, 20.0, 30.0}));
}

TEST(MarkupsJson, OtherMarkupTypesAreIgnored) {
  auto r = parseSeeds(R"({"markups":[{"type":"Curve","name":"c","controlPoints":[]},
                        {"type":"Fiducial","name":"femur","controlPoints":[{"position":[1,2,3]}]}]})",
                      "mixed.mrk.json");
  ASSERT_TRUE(r) << r.error().message;
  ASSERT_EQ(r->size(), 1u);
  EXPECT_EQ((*r)[0].name, "femur");
}

struct BadMarkups {
  const char* json;
  const char* message;
};

void PrintTo(const BadMarkups& b, std::ostream* out) { *out << b.message; }

class MarkupsJsonErrors : public ::testing::TestWithParam<BadMarkups> {};

TEST_P(MarkupsJsonErrors, AreOneLineNamingTheFileAndTheProblem) {
  auto r = parseSeeds(GetParam().json, "bad.mrk.json");
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().kind, ErrorKind::BadInput);
  EXPECT_NE(r.error().message.find("bad.mrk.json"), std::string::npos) << r.error().message;
  EXPECT_NE(r.error().message.find(GetParam().message), std::string::npos) << r.error().message;
  EXPECT_EQ(r.error().message.find('\n'), std::string::npos);
}

INSTANTIATE_TEST_SUITE_P(
    Cases, MarkupsJsonErrors,
    ::testing::Values(BadMarkups{"{\"markups\": [", "not valid JSON"},
                      BadMarkups{"{\"points\": []}", "no 'markups' list"},
                      BadMarkups{"{\"markups\": []}", "no point lists"},
                      BadMarkups{R"({"markups":[{"type":"Fiducial","controlPoints":[]}]})", "has no name"},
                      BadMarkups{R"({"markups":[{"name":"a","coordinateSystem":"XYZ"}]})", "coordinateSystem 'XYZ'"},
                      BadMarkups{R"({"markups":[{"name":"a","controlPoints":[{"position":[1,2]}]}]})", "three numbers"},
                      BadMarkups{R"({"markups":[{"name":"a","controlPoints":[{"position":[1,"x",2]}]}]})",
                                 "three numbers"},
                      BadMarkups{R"({"markups":[{"name":"a","controlPoints":[{}]}]})", "has no position"},
                      BadMarkups{R"({"markups":[{"name":"a"},{"name":"a"}]})", "two point lists are named 'a'"},
                      // Found by fuzz_markups_json: a number beyond a double threw out of the parser.
                      BadMarkups{R"({"markups":[{"name":"a","controlPoints":[{"position":[1,2,21.9374e999]}]}]})",
                                 "a number too large for a double"},
                      // Found after fuzzing (a value of another type than read): type_error escaped.
                      BadMarkups{R"({"markups":[{"type":5}]})", "a value of the wrong type"}));

TEST(MarkupsJson, EveryTruncationOfAValidFileIsAnErrorNotACrash) {
  const std::string text = formatSeeds({{"femur", {{1, 2, 3}, {4, 5, 6}}, Rgb{1, 0, 0}}});
  for (size_t n = 0; n + 1 < text.size(); ++n) {
    auto r = parseSeeds(text.substr(0, n), "cut.mrk.json");
    EXPECT_FALSE(r) << "accepted a file cut at byte " << n;
  }
}

}  // namespace
}  // namespace osteon::formats
