// osteon run's window driven by real X events (xdotool, on an X server of the
// test's own), as a teacher's lesson is used: Enter steps on, Backspace steps back
// (the bones and the captions as they were), the student's own moves between steps
// (key nudges) are undone and redone with Ctrl+Z / Ctrl+Y, and a check holds the
// lesson until what the student did passes it. Where the bones were at each point
// is read back from the placements Ctrl+S saves.

#include <gtest/gtest.h>

#include <fstream>

#include "CliRunner.h"
#include "XWindowDriver.h"
#include "formats/PlacementsFile.h"
#include "support/TempDir.h"

namespace osteon {
namespace {

constexpr int kLessonWidth = 800, kLessonHeight = 600;

// The patella's translation in the placements Ctrl+S wrote (then removed).
std::optional<Vec3> savedPatella(const std::filesystem::path& file) {
  if (!test::waitFor([&] { return std::filesystem::exists(file); }, 10)) return std::nullopt;
  std::optional<Vec3> patella;
  test::waitFor(
      [&] {
        auto placements = formats::readPlacements(file);
        if (!placements) return false;  // still being renamed into place
        for (const formats::BonePlacement& p : *placements)
          if (p.name == "patella") patella = p.pose.translation_mm;
        return true;
      },
      5);
  std::filesystem::remove(file);
  return patella;
}

TEST(SceneWindowXEvents, EnterStepsOnBackspaceStepsBackAndTheStudentsUndoableMovesPassTheCheck) {
  OSTEON_REQUIRE_X_TOOLS();
  test::TempDir dir;
  const test::PrivateXServer xserver(dir.path(), kLessonWidth, kLessonHeight);
  ASSERT_FALSE(xserver.display().empty()) << "Xvfb did not start";
  auto key = [&](const std::string& keys) { return std::system(xserver.on("xdotool key " + keys).c_str()) == 0; };
  std::ofstream(dir / "lesson.scene.yaml") << "osteon_scene_script: 1\n"
                                              "title: Put the patella back\n"
                                              "bones: {phantom: {}}\n"
                                              "display: {size: 800x600}\n"
                                              "steps:\n"
                                              "  - caption: one\n"
                                              "  - wait: key\n"                                  // step 2
                                              "  - move: {bone: patella, by_mm: [0, -20, 0]}\n"  // towards the viewer
                                              "  - caption: two\n"
                                              "  - wait: key\n"  // step 5
                                              "  - check: {pose: patella, target: segmented, within_mm: 0.5}\n"
                                              "  - caption: three\n";
  const std::filesystem::path saved = dir / "out" / "lesson.scene.json";  // Ctrl+S: OUTPUT/SCRIPT-NAME.scene.json
  const test::WindowProcess lesson(
      xserver,
      std::string(OSTEON_EXECUTABLE) + " run " + (dir / "lesson.scene.yaml").string() + " -o " + (dir / "out").string(),
      dir.path());
  ASSERT_FALSE(test::takeKeyboard(xserver, "Osteon", saved, lesson, 50, 50).empty());

  ASSERT_TRUE(key("Return"));  // past the first wait: the patella moved, waiting again
  ASSERT_TRUE(key("ctrl+s"));
  auto patella = savedPatella(saved);
  ASSERT_TRUE(patella) << lesson.printed();
  EXPECT_NEAR((*patella)[1], -20, 1e-9) << lesson.printed();

  ASSERT_TRUE(key("BackSpace"));  // back to the first wait: the patella where it was
  ASSERT_TRUE(key("ctrl+s"));
  patella = savedPatella(saved);
  ASSERT_TRUE(patella) << lesson.printed();
  EXPECT_NEAR((*patella)[1], 0, 1e-9) << lesson.printed();

  // On to the check: it fails (the patella 20 mm out) and holds the lesson.
  ASSERT_TRUE(key("Return"));
  ASSERT_TRUE(key("Return"));
  // The student puts it back: Tab to the patella (the fourth bone), 20 nudges of 1 mm away from the viewer.
  ASSERT_TRUE(key("Tab Tab Tab Tab"));
  ASSERT_TRUE(key("--repeat 20 --delay 20 Next"));
  ASSERT_TRUE(key("ctrl+z"));  // one nudge undone: 1 mm out, still failing
  ASSERT_TRUE(key("Return"));
  ASSERT_TRUE(key("ctrl+s"));
  patella = savedPatella(saved);
  ASSERT_TRUE(patella) << lesson.printed();
  EXPECT_NEAR((*patella)[1], -1, 1e-6) << lesson.printed();
  ASSERT_TRUE(key("ctrl+y"));  // redone: in place; Enter judges again, it passes, the lesson ends
  ASSERT_TRUE(key("Return"));
  ASSERT_TRUE(key("ctrl+s"));
  patella = savedPatella(saved);
  ASSERT_TRUE(patella) << lesson.printed();
  EXPECT_NEAR((*patella)[1], 0, 1e-6) << lesson.printed();
  ASSERT_TRUE(key("Escape"));
  EXPECT_EQ(lesson.exitCode(), 0) << lesson.printed();
  EXPECT_NE(lesson.printed().find("check holds: step 6 (check): patella 0 mm and 0° from 'segmented'"),
            std::string::npos)
      << lesson.printed();
}

}  // namespace
}  // namespace osteon
