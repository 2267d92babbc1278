// Scene scripts (.scene.yaml): the shipped scenes parse; every kind of bad script
// is refused with one line naming the file, the step and the key.

#include <gtest/gtest.h>

#include <filesystem>

#include "formats/SceneScript.h"

namespace osteon::formats {
namespace {

const std::filesystem::path kScenes = std::filesystem::path(OSTEON_CONFIG_DIR) / "scenes";
const std::vector<std::string> kBones = {"femur", "tibia", "fibula", "patella"};
const std::vector<std::string> kPlacements = {"segmented", "truth"};

const std::string kHeader = "osteon_scene_script: 1\nbones: {phantom: {}}\n";

Expected<SceneScript> parse(const std::string& text) { return parseSceneScript(kHeader + text, "lesson.scene.yaml"); }

// The message of a script that parses but does not fit the bones.
std::string misfit(const std::string& steps) {
  auto script = parse(steps);
  EXPECT_TRUE(script) << script.error().message;
  if (!script) return "";
  Status s = checkSceneScript(*script, kBones, kPlacements);
  EXPECT_FALSE(s);
  return s ? "" : s.error().message;
}

std::string refusal(const std::string& steps) {
  auto script = parse(steps);
  EXPECT_FALSE(script);
  return script ? "" : script.error().message;
}

TEST(SceneScript, EveryShippedSceneParses) {
  int scenes = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kScenes)) {
    auto script = readSceneScript(entry.path());
    ASSERT_TRUE(script) << script.error().message;
    EXPECT_FALSE(script->steps.empty());
    ++scenes;
  }
  EXPECT_GE(scenes, 4);  // the tour, the lesson, the CAVE and the stereo-monitor demos
}

TEST(SceneScript, ReadsEachKindOfStep) {
  auto script = parse(
      "title: t\nstart: truth\nscale: {fill: 0.7}\nviews: {front: {from: anterior, turn_deg: 20}}\n"
      "steps:\n"
      "  - caption: hello\n"
      "  - view: front\n"
      "  - hide: [femur, patella]\n"
      "  - show: all\n"
      "  - highlight: tibia\n"
      "  - names: on\n"
      "  - distance: [femur, tibia]\n"
      "  - lock: tibia\n"
      "  - unlock: tibia\n"
      "  - pose: {bone: tibia, to: truth, seconds: 2, headless_only: true}\n"
      "  - move: {bones: [femur, tibia], by_mm: [1, 2, 3]}\n"
      "  - rotate: {bone: femur, axis: [0, 0, 1], degrees: 30, about_mm: [0, 0, 0]}\n"
      "  - wait: 1.5\n"
      "  - wait: key\n"
      "  - check: {distance: [femur, tibia], min_mm: 1, max_mm: 5}\n"
      "  - check: {pose: all, target: truth, within_mm: 0.5, within_deg: 1}\n"
      "  - check: {crossing_pairs: [femur, tibia], below: 3}\n"
      "  - check: {no_overlap: all}\n"
      "  - screenshot: a.png\n");
  ASSERT_TRUE(script) << script.error().message;
  ASSERT_EQ(script->steps.size(), 19u);
  EXPECT_EQ(*script->fill, 0.7);
  EXPECT_EQ(script->views.at("front").turn_deg, 20);
  EXPECT_EQ(script->steps[2].bones, (std::vector<std::string>{"femur", "patella"}));
  EXPECT_TRUE(script->steps[3].bones.empty());  // all
  EXPECT_TRUE(script->steps[9].headless_only);
  EXPECT_EQ(script->steps[9].seconds, 2);
  EXPECT_EQ(script->steps[10].vector, (Vec3{1, 2, 3}));
  EXPECT_EQ(*script->steps[11].pivot, (Vec3{0, 0, 0}));
  EXPECT_EQ(script->steps[12].seconds, 1.5);
  EXPECT_EQ(script->steps[13].wait_for, WaitFor::Key);
  EXPECT_EQ(script->steps[14].check.max_mm, 5);
  EXPECT_EQ(script->steps[15].check.kind, SceneCheckKind::PoseNear);
  EXPECT_EQ(*script->steps[16].check.below, 3);
  EXPECT_TRUE(checkSceneScript(*script, kBones, kPlacements));
}

TEST(SceneScript, ReadsTheDriversStepsAsOsteonViewsScreenshotsUseThem) {
  auto script = parse(
      "steps:\n  - select: femur\n  - select: none\n  - replay: 2.2\n"
      "  - save_placements: after.scene.json\n");
  ASSERT_TRUE(script) << script.error().message;
  EXPECT_EQ(script->steps[0].bones, std::vector<std::string>{"femur"});
  EXPECT_TRUE(script->steps[1].bones.empty());
  EXPECT_EQ(script->steps[2].seconds, 2.2);
  EXPECT_EQ(script->steps[3].file, "after.scene.json");
  EXPECT_NE(refusal("steps:\n  - replay: soon\n").find("step 1 (replay): must be seconds"), std::string::npos);
  EXPECT_NE(refusal("steps:\n  - save_placements: a.txt\n").find("not a .scene.json"), std::string::npos);
  EXPECT_NE(misfit("steps:\n  - select: radius\n").find("step 1 (select): no bone named 'radius'"), std::string::npos);
}

// A lesson framed: a view in place that frames some bones and comes closer, names of
// some bones only, the pair table asked for; a framed bone that is not there is named.
TEST(SceneScript, AViewFramesSomeBonesNamesAreShownForSomeAndTheTableIsAsked) {
  auto script = parse(
      "table: on\nviews:\n  close: {from: left, frame: [femur, tibia], zoom: 2}\nsteps:\n"
      "  - view: {frame: [patella], zoom: 1.5}\n  - names: [patella, femur]\n  - view: close\n  - names: on\n");
  ASSERT_TRUE(script) << script.error().message;
  EXPECT_TRUE(script->table);
  EXPECT_EQ(script->views.at("close").frame, (std::vector<std::string>{"femur", "tibia"}));
  EXPECT_EQ(script->views.at("close").zoom, 2);
  const SceneStep& framed = script->steps[0];
  ASSERT_TRUE(framed.framing);
  EXPECT_EQ(framed.view, "step 1");
  EXPECT_EQ(script->views.at("step 1").frame, (std::vector<std::string>{"patella"}));
  EXPECT_EQ(script->views.at("step 1").zoom, 1.5);
  EXPECT_EQ(script->steps[1].bones, (std::vector<std::string>{"patella", "femur"}));
  EXPECT_TRUE(script->steps[1].on);
  EXPECT_TRUE(script->steps[3].bones.empty());
  EXPECT_TRUE(checkSceneScript(*script, kBones, kPlacements));
  EXPECT_FALSE(parse("steps:\n  - caption: a\n")->table);  // a lesson's default: no table

  EXPECT_EQ(misfit("steps:\n  - view: {frame: [tibbia]}\n"),
            "lesson.scene.yaml: step 1 (view): frame: no bone named 'tibbia' in this scene (femur, tibia, fibula, "
            "patella)");
  EXPECT_NE(refusal("steps:\n  - view: {frame: [femur], zoom: 0}\n").find("zoom"), std::string::npos);
  EXPECT_NE(refusal("steps:\n  - view: {frame: [femur], size: 2}\n").find("unknown key"), std::string::npos);
}

TEST(SceneScript, AnUnknownKeyIsNamedWithItsStep) {
  const std::string m = refusal("steps:\n  - caption: a\n  - move: {bone: femur, by: [1, 2, 3]}\n");
  EXPECT_NE(m.find("lesson.scene.yaml:5"), std::string::npos) << m;
  EXPECT_NE(m.find("step 2 (move)"), std::string::npos) << m;
  EXPECT_NE(m.find("by"), std::string::npos) << m;
  EXPECT_EQ(m.find('\n'), std::string::npos) << m;
  const std::string top = refusal("stpes: []\nsteps:\n  - caption: a\n");
  EXPECT_NE(top.find("stpes: unknown key"), std::string::npos) << top;
}

TEST(SceneScript, AnUnknownActionIsNamedWithTheActionsThereAre) {
  const std::string m = refusal("steps:\n  - caption: a\n  - mvoe: {bone: femur}\n");
  EXPECT_NE(m.find("step 2: unknown action 'mvoe'"), std::string::npos) << m;
  EXPECT_NE(m.find("rotate"), std::string::npos) << m;
}

TEST(SceneScript, BrokenYamlNamesTheFileAndLine) {
  auto script = parseSceneScript(kHeader + "steps:\n  - caption: [unclosed\n", "lesson.scene.yaml");
  ASSERT_FALSE(script);
  EXPECT_NE(script.error().message.find("lesson.scene.yaml:"), std::string::npos) << script.error().message;
  EXPECT_NE(script.error().message.find("not valid YAML"), std::string::npos) << script.error().message;
  auto not_a_script = parseSceneScript("osteon_scene: 1\nbones: []\n", "placements.scene.json");
  ASSERT_FALSE(not_a_script);
  EXPECT_NE(not_a_script.error().message.find("not an Osteon scene script"), std::string::npos);
}

TEST(SceneScript, AnUnknownBoneIsNamedWithItsStepAndTheBonesThereAre) {
  const std::string m = misfit("steps:\n  - caption: a\n  - highlight: [femur, tibbia]\n");
  EXPECT_NE(m.find("step 2 (highlight): no bone named 'tibbia'"), std::string::npos) << m;
  EXPECT_NE(m.find("femur, tibia, fibula, patella"), std::string::npos) << m;
}

TEST(SceneScript, ACheckOnAMissingBoneIsNamedWithItsStep) {
  const std::string m = misfit("steps:\n  - check: {distance: [femur, tibia-lateral-fragment], max_mm: 1}\n");
  EXPECT_NE(m.find("step 1 (check): no bone named 'tibia-lateral-fragment'"), std::string::npos) << m;
  const std::string target = misfit("steps:\n  - check: {pose: femur, target: reduced}\n");
  EXPECT_NE(target.find("step 1 (check): no placement named 'reduced'"), std::string::npos) << target;
}

TEST(SceneScript, AStepOutOfOrderIsNamed) {
  const std::string m = misfit("steps:\n  - lock: femur\n  - unlock: [femur, tibia]\n");
  EXPECT_NE(m.find("step 2 (unlock): 'tibia' is not locked here"), std::string::npos) << m;
  const std::string view = misfit("views: {front: {from: anterior}}\nsteps:\n  - view: side\n");
  EXPECT_NE(view.find("step 1 (view): no view named 'side'"), std::string::npos) << view;
}

TEST(SceneScript, BadValuesAreNamedWithTheirKey) {
  EXPECT_NE(refusal("steps:\n  - distance: [femur, femur]\n").find("two different bones"), std::string::npos);
  EXPECT_NE(refusal("steps:\n  - wait: later\n").find("step 1 (wait): 'later' is not seconds, key or button"),
            std::string::npos);
  EXPECT_NE(refusal("steps:\n  - screenshot: a.jpg\n").find("not a .png"), std::string::npos);
  EXPECT_NE(refusal("steps:\n  - rotate: {bone: femur, axis: [0, 0, 0], degrees: 3}\n").find("must not be zero"),
            std::string::npos);
  EXPECT_NE(refusal("steps:\n  - check: {pose: femur}\n").find("target"), std::string::npos);
  EXPECT_NE(refusal("steps:\n  - check: {distance: [femur, tibia], overlap: all}\n").find("must check one of"),
            std::string::npos);
  EXPECT_NE(refusal("steps: []\n").find("steps: must be a list of steps"), std::string::npos);
  auto version = parseSceneScript("osteon_scene_script: 2\nbones: {phantom: {}}\nsteps: [caption: a]\n", "v.yaml");
  ASSERT_FALSE(version);
  EXPECT_NE(version.error().message.find("version 2"), std::string::npos) << version.error().message;
}

}  // namespace
}  // namespace osteon::formats
