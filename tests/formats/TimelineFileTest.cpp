#include <gtest/gtest.h>

#include "formats/TimelineFile.h"

namespace osteon::formats {
namespace {

TEST(TimelineFile, KeysKeepTheirPosesAndButtons) {
  auto keys = parseTimeline(R"({"osteon_timeline": 1, "keys": [
      {"t": 0, "head": {"position_mm": [0, 0, 600]}},
      {"t": 0.5, "stylus": {"position_mm": [1, 2, 3], "rotation": [[0, -1, 0], [1, 0, 0], [0, 0, 1]]},
       "big_button": 0.25, "small_button": true}]})",
                            "t.json");
  ASSERT_TRUE(keys) << keys.error().message;
  ASSERT_EQ(keys->size(), 2u);
  EXPECT_FALSE((*keys)[0].stylus);
  EXPECT_EQ((*keys)[0].head->translation_mm, (Vec3{0, 0, 600}));
  EXPECT_EQ((*keys)[1].stylus->translation_mm, (Vec3{1, 2, 3}));
  EXPECT_EQ((*keys)[1].stylus->rotation[0][1], -1);
  EXPECT_EQ((*keys)[1].big_button, 0.25);
  EXPECT_TRUE((*keys)[1].small_button);
}

TEST(TimelineFile, BadTimelinesAreRefusedNamingTheKey) {
  const std::pair<const char*, const char*> cases[] = {
      {"[", "not valid JSON"},
      {R"({"keys": []})", "not an Osteon timeline"},
      // Found by fuzz_timeline_json: a version beyond an int was converted (undefined behaviour).
      {R"({"osteon_timeline": 1.6e73, "keys": [{"t": 0}]})", "not an Osteon timeline"},
      {R"({"osteon_timeline": 1, "keys": [{"stylus": {"position_mm": [0, 0, 0]}}]})", "key 1 has no time"},
      {R"({"osteon_timeline": 1, "keys": [{"t": 1}, {"t": 1}]})", "key 2: times must increase"},
      {R"({"osteon_timeline": 1, "keys": [{"t": 0, "stylus": {"position_mm": [0, 0]}}]})", "key 1 stylus: position_mm"},
      {R"({"osteon_timeline": 1, "keys": [{"t": 0, "head": {"position_mm": [0, 0, 0], "rotation": [[2,0,0],[0,1,0],[0,0,1]]}}]})",
       "key 1 head: rotation is not a proper rotation"},
      {R"({"osteon_timeline": 1, "keys": [{"t": 0, "big_button": 1.5}]})", "within 0"},
      {R"({"osteon_timeline": 1, "keys": [{"t": 0, "small_button": 1}]})", "small_button is not true or false"},
  };
  for (const auto& [text, why] : cases) {
    auto keys = parseTimeline(text, "bad.json");
    ASSERT_FALSE(keys) << text;
    EXPECT_NE(keys.error().message.find("bad.json"), std::string::npos) << keys.error().message;
    EXPECT_NE(keys.error().message.find(why), std::string::npos) << keys.error().message;
  }
}

}  // namespace
}  // namespace osteon::formats
