// The studio script format: every action with its keys, and bad scripts refused
// with one line naming the step.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <iterator>
#include <set>

#include "formats/StudioScript.h"
#include "support/TempDir.h"

namespace osteon::formats {
namespace {

TEST(StudioScript, EveryActionReadsBackAsWritten) {
  auto actions = parseStudioScript(R"({"osteon_studio_script": 1, "steps": [
      {"do": "find_seeds"},
      {"do": "accept_near", "at_lps_mm": [1.5, -2, 3], "radius_mm": 8, "bone": "femur"},
      {"do": "paint", "at_lps_mm": [0, 0, 1], "radius_mm": 2.5, "bone": "femur", "shape": "disc", "axis": 1},
      {"do": "split", "bone": "tibia", "at_lps_mm": [0, 0, 0], "to_lps_mm": [0, 10, 0], "new_bone": "fragment"},
      {"do": "add_bone", "bone": "patella", "colour": [0.5, 0.25, 1]},
      {"do": "erase", "at_lps_mm": [0, 0, 1], "radius_mm": 1, "path_lps_mm": [[1, 0, 1], [2, 0.5, 1]]},
      {"do": "undo"}, {"do": "save_labels", "path": "out.seg.nrrd"},
      {"do": "accept_in_box", "at_lps_mm": [0, 0, 0], "to_lps_mm": [10, 10, 1.5], "bone": "tibia"},
      {"do": "discard_in_box", "at_lps_mm": [-1, -2, -3], "to_lps_mm": [1, 2, 3]},
      {"do": "accept_group", "at_lps_mm": [4, 5, 6], "radius_mm": 0.5, "bone": "fibula"},
      {"do": "move_seed", "at_lps_mm": [4, 5, 6], "radius_mm": 1, "to_lps_mm": [7, 5, 6]},
      {"do": "delete_near", "at_lps_mm": [7, 5, 6], "radius_mm": 2},
      {"do": "set_threshold", "bone": "femur", "lower_hu": 350}, {"do": "segment", "full": true}]})",
                                   "ui.json");
  ASSERT_TRUE(actions) << actions.error().message;
  ASSERT_EQ(actions->size(), 15u);
  EXPECT_TRUE((*actions)[14].full);
  EXPECT_EQ((*actions)[13].kind, StudioActionKind::SetThreshold);
  EXPECT_EQ((*actions)[13].lower_hu, 350);
  EXPECT_EQ((*actions)[8].kind, StudioActionKind::AcceptInBox);
  EXPECT_EQ((*actions)[8].to_lps_mm, (Vec3{10, 10, 1.5}));
  EXPECT_EQ((*actions)[9].kind, StudioActionKind::DiscardInBox);
  EXPECT_EQ((*actions)[10].kind, StudioActionKind::AcceptGroup);
  EXPECT_EQ((*actions)[10].bone, "fibula");
  EXPECT_EQ((*actions)[11].kind, StudioActionKind::MoveSeed);
  EXPECT_EQ((*actions)[12].kind, StudioActionKind::DeleteNear);
  EXPECT_EQ((*actions)[1].kind, StudioActionKind::AcceptNear);
  EXPECT_EQ((*actions)[1].at_lps_mm, (Vec3{1.5, -2, 3}));
  EXPECT_EQ((*actions)[2].disc, true);
  EXPECT_EQ((*actions)[2].axis, 1);
  EXPECT_EQ((*actions)[3].new_bone, "fragment");
  EXPECT_EQ((*actions)[3].axis, 2);  // the default: an axial slice
  ASSERT_TRUE((*actions)[4].colour);
  EXPECT_TRUE((*actions)[5].bone.empty());
  EXPECT_EQ((*actions)[5].path_lps_mm, (std::vector<Vec3>{{1, 0, 1}, {2, 0.5, 1}}));
  EXPECT_TRUE((*actions)[2].path_lps_mm.empty());

  auto again = parseStudioScript(formatStudioScript(*actions), "log.json");
  ASSERT_TRUE(again) << again.error().message;
  ASSERT_EQ(again->size(), actions->size());
  for (size_t n = 0; n < actions->size(); ++n) {
    EXPECT_EQ((*again)[n].kind, (*actions)[n].kind) << n;
    EXPECT_EQ((*again)[n].at_lps_mm, (*actions)[n].at_lps_mm) << n;
    EXPECT_EQ((*again)[n].to_lps_mm, (*actions)[n].to_lps_mm) << n;
    EXPECT_EQ((*again)[n].lower_hu, (*actions)[n].lower_hu) << n;
    EXPECT_EQ((*again)[n].margin_mm, (*actions)[n].margin_mm) << n;
    EXPECT_EQ((*again)[n].full, (*actions)[n].full) << n;
    EXPECT_EQ((*again)[n].radius_mm, (*actions)[n].radius_mm) << n;
    EXPECT_EQ((*again)[n].bone, (*actions)[n].bone) << n;
    EXPECT_EQ((*again)[n].path, (*actions)[n].path) << n;
    EXPECT_EQ((*again)[n].path_lps_mm, (*actions)[n].path_lps_mm) << n;
  }
}

struct BadScript {
  const char* steps;
  const char* message;
};

class StudioScriptErrors : public ::testing::TestWithParam<BadScript> {};

TEST_P(StudioScriptErrors, AreOneLineNamingTheStep) {
  const std::string text =
      std::string(R"({"osteon_studio_script": 1, "steps": [{"do": "find_seeds"}, )") + GetParam().steps + "]}";
  auto r = parseStudioScript(text, "ui.json");
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().message, GetParam().message);
}

INSTANTIATE_TEST_SUITE_P(
    Steps, StudioScriptErrors,
    ::testing::Values(
        BadScript{R"({"do": "frobnicate"})",
                  "ui.json: step 2: unknown action 'frobnicate' (find_seeds, accept_near, discard_near, accept_in_box, "
                  "discard_in_box, assign_in_box, accept_group, move_seed, delete_near, add_seed, "
                  "open_seeds, segment, confidence, add_bone, paint, erase, assign_piece, merge, split, set_threshold, "
                  "margin, undo, redo, "
                  "save_labels, "
                  "save_seeds, save_log, set_crosshair, set_window, save_slices, screenshot)"},
        BadScript{R"({"do": "accept_near", "at_lps_mm": [0, 0, 0], "radius_mm": 5})",
                  "ui.json: step 2 (accept_near): no 'bone'"},
        BadScript{R"({"do": "segment", "bone": "femur"})", "ui.json: step 2 (segment): unknown key 'bone'"},
        BadScript{R"({"do": "paint", "at_lps_mm": [0, 0], "radius_mm": 5, "bone": "femur"})",
                  "ui.json: step 2 (paint): at_lps_mm is not a list of three numbers"},
        BadScript{R"({"do": "paint", "at_lps_mm": [0, 0, 0], "radius_mm": -1, "bone": "femur"})",
                  "ui.json: step 2 (paint): radius_mm is not a positive number"},
        BadScript{
            R"({"do": "split", "bone": "a", "at_lps_mm": [0, 0, 0], "to_lps_mm": [1, 0, 0], "new_bone": "b", "axis": 3})",
            "ui.json: step 2 (split): axis is not 0, 1 or 2"},
        BadScript{R"({"do": "erase", "at_lps_mm": [0, 0, 0], "radius_mm": 1, "path_lps_mm": [[1, 0]]})",
                  "ui.json: step 2 (erase): path_lps_mm[0] is not a list of three numbers"},
        BadScript{R"({"bone": "femur"})", "ui.json: step 2: no \"do\" naming its action"}));

TEST(StudioScript, AThresholdBrushKeepsItsHuRangeAndABadRangeIsRefused) {
  auto actions = parseStudioScript(R"({"osteon_studio_script": 1, "steps": [
      {"do": "paint", "at_lps_mm": [0, 0, 1], "radius_mm": 4, "bone": "femur", "hu_range": [200, 1900]},
      {"do": "paint", "at_lps_mm": [0, 0, 1], "radius_mm": 4, "bone": "femur"}]})",
                                   "ui.json");
  ASSERT_TRUE(actions) << actions.error().message;
  const labelling::BrushMaskUses in_range{{"hu_range", {200, 1900}}};
  EXPECT_EQ((*actions)[0].brush_masks, in_range);
  EXPECT_TRUE((*actions)[1].brush_masks.empty());
  auto again = parseStudioScript(formatStudioScript(*actions), "log.json");
  ASSERT_TRUE(again) << again.error().message;
  EXPECT_EQ((*again)[0].brush_masks, in_range);
  EXPECT_TRUE((*again)[1].brush_masks.empty());
  for (const char* range : {"[1900, 200]", "[200]", "[-2000, 0]", "[0, 4000]", "[0.5, 100]", "\"bone\""}) {
    auto bad = parseStudioScript(
        std::string(
            R"({"osteon_studio_script": 1, "steps": [{"do": "paint", "at_lps_mm": [0, 0, 1], "radius_mm": 4, "bone": "femur", "hu_range": )") +
            range + "}]}",
        "ui.json");
    ASSERT_FALSE(bad) << range;
    EXPECT_EQ(
        bad.error().message,
        "ui.json: step 1 (paint): hu_range is not [lower, upper]: whole numbers of HU in -1024 … 3071, lower first")
        << range;
  }
  auto on_erase = parseStudioScript(R"({"osteon_studio_script": 1, "steps": [
      {"do": "erase", "at_lps_mm": [0, 0, 1], "radius_mm": 4, "hu_range": [200, 1900]}]})",
                                    "ui.json");
  ASSERT_FALSE(on_erase);
  EXPECT_EQ(on_erase.error().message, "ui.json: step 1 (erase): unknown key 'hu_range'");
}

// Every brush mask of labelling's table is a key paint takes, written back as read;
// a flag's only value is true.
TEST(StudioScript, EveryBrushMaskIsAPaintKeyAndAFlagMaskTakesOnlyTrue) {
  const StudioActionRow& paint = studioActionRow(StudioActionKind::Paint);
  for (const labelling::BrushMaskRow& mask : labelling::brushMaskRows())
    EXPECT_EQ(std::count(paint.optional.begin(), paint.optional.end(), mask.key), 1) << mask.key;
  auto both = parseStudioScript(R"({"osteon_studio_script": 1, "steps": [
      {"do": "paint", "at_lps_mm": [0, 0, 1], "radius_mm": 4, "bone": "femur", "hu_range": [200, 1900],
       "spare_other_bones": true}]})",
                                "ui.json");
  ASSERT_TRUE(both) << both.error().message;
  const labelling::BrushMaskUses expected{{"hu_range", {200, 1900}}, {"spare_other_bones", {0, 0}}};
  EXPECT_EQ((*both)[0].brush_masks, expected);
  EXPECT_NE(formatStudioScript(*both).find("\"spare_other_bones\": true"), std::string::npos);
  auto again = parseStudioScript(formatStudioScript(*both), "log.json");
  ASSERT_TRUE(again) << again.error().message;
  EXPECT_EQ((*again)[0].brush_masks, expected);
  auto off = parseStudioScript(R"({"osteon_studio_script": 1, "steps": [
      {"do": "paint", "at_lps_mm": [0, 0, 1], "radius_mm": 4, "bone": "femur", "spare_other_bones": false}]})",
                               "ui.json");
  ASSERT_FALSE(off);
  EXPECT_EQ(off.error().message, "ui.json: step 1 (paint): spare_other_bones is not true (leave it out for off)");
}

TEST(StudioScript, EveryRowNamesItsOwnActionOnceAndTheFlagsAgreeWithTheSaveAndViewActions) {
  std::set<std::string> names;
  for (const StudioActionRow& row : studioActionRows()) {
    EXPECT_TRUE(names.insert(row.name).second) << row.name;
    EXPECT_EQ(&studioActionRow(row.kind), &row) << row.name;
    EXPECT_STREQ(actionName(row.kind), row.name);
    EXPECT_FALSE(row.has(kViewAction) && (row.has(kChangesLabels) || row.has(kSaveAction))) << row.name;
  }
  EXPECT_EQ(names.size(), static_cast<size_t>(StudioActionKind::Screenshot) + 1);  // every kind has its row
  EXPECT_TRUE(isSaveAction(StudioActionKind::SaveLog));
  EXPECT_TRUE(isViewAction(StudioActionKind::SetWindow));
  EXPECT_FALSE(isViewAction(StudioActionKind::Paint));
  EXPECT_TRUE(studioActionRow(StudioActionKind::Segment).has(kRunsLong));
  EXPECT_TRUE(studioActionRow(StudioActionKind::Paint).has(kGivesABone));
}

TEST(StudioScript, TheViewsActionsAreTheViewsAndAWindowNeedsBothOrAPreset) {
  auto view = parseStudioScript(R"({"osteon_studio_script": 1, "steps": [
      {"do": "set_crosshair", "at_lps_mm": [1, 2, 3]}, {"do": "set_window", "preset": "soft_tissue"},
      {"do": "set_window", "window": 2000, "level": 300}, {"do": "save_slices", "path": "v"}]})",
                                "ui.json");
  ASSERT_TRUE(view) << view.error().message;
  for (const StudioAction& a : *view) EXPECT_TRUE(isViewAction(a.kind)) << actionName(a.kind);
  EXPECT_FALSE(isViewAction(StudioActionKind::Paint));
  EXPECT_EQ((*view)[2].window, 2000);
  EXPECT_EQ((*view)[2].level, 300);
  auto half =
      parseStudioScript(R"({"osteon_studio_script": 1, "steps": [{"do": "set_window", "window": 400}]})", "ui.json");
  ASSERT_FALSE(half);
  EXPECT_EQ(half.error().message, "ui.json: step 1 (set_window): give both a window and a level");
}

TEST(StudioScript, NotAScriptOrAnotherVersionIsRefused) {
  EXPECT_FALSE(parseStudioScript("{\"steps\": []}", "ui.json"));
  auto v2 = parseStudioScript(R"({"osteon_studio_script": 2, "steps": []})", "ui.json");
  ASSERT_FALSE(v2);
  EXPECT_EQ(v2.error().message, "ui.json: studio script version 2 is not supported (1)");
  EXPECT_FALSE(parseStudioScript("{\"osteon_studio_script\": 1, \"steps\": [", "ui.json"));
}

TEST(StudioScript, ASessionFileKeepsTheViewAndRefusesABadOne) {
  StudioSessionFile session;
  session.ct.path = "knee.nrrd";
  session.ct.size = {4, 5, 6};
  session.ct.checksum = 0x1234abcd;
  session.log = {makeAction(StudioActionKind::FindSeeds)};
  session.view = StudioViewState{{1.5, -2, 30.25}, 400, 40, 0.7};
  const std::string text = [&] {
    test::TempDir dir;
    EXPECT_TRUE(writeStudioSession(session, dir / "s.session.json"));
    std::ifstream in(dir / "s.session.json");
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }();
  auto read = parseStudioSession(text, "s.session.json");
  ASSERT_TRUE(read) << read.error().message;
  ASSERT_TRUE(read->view);
  EXPECT_EQ(read->view->crosshair_lps_mm, (Vec3{1.5, -2, 30.25}));
  EXPECT_EQ(read->view->window, 400);
  EXPECT_EQ(read->view->level, 40);
  EXPECT_EQ(read->view->overlay_opacity, 0.7);
  ASSERT_EQ(read->log.size(), 1u);

  ASSERT_NE(text.find(",\n  \"view\""), std::string::npos) << text;  // the last key
  const std::string without = text.substr(0, text.find(",\n  \"view\"")) + "\n}\n";
  auto older = parseStudioSession(without, "old.session.json");  // a file from before views were kept
  ASSERT_TRUE(older) << older.error().message << "\n" << without;
  EXPECT_FALSE(older->view);

  std::string bad = text;
  bad.replace(bad.find("\"window\": 400"), 14, "\"window\": -4");
  auto refused = parseStudioSession(bad, "bad.session.json");
  ASSERT_FALSE(refused);
  EXPECT_EQ(refused.error().message, "bad.session.json: view window is not a positive number");
}

}  // namespace
}  // namespace osteon::formats
