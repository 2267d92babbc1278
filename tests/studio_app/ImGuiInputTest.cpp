// The studio's Dear ImGui layer: a click shorter than a frame still lasts a frame
// (ImGui 1.86 reads the buttons once a frame), and the panels' font has the
// characters the program's texts use beyond Latin-1.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "ImGuiInputQueue.h"
#include "ImGuiLayer.h"

namespace osteon::studio_app {
namespace {

TEST(ImGuiInput, APressAndItsReleaseInOneFrameAreSeenOneFrameEach) {
  ImGuiInputQueue queue;
  bool down[ImGuiInputQueue::kButtons] = {};
  queue.push(0, true);  // a 20 ms click: both before the next frame
  queue.push(0, false);
  queue.push(1, true);  // another button, pressed and held
  queue.nextFrame(down);
  EXPECT_TRUE(down[0]);
  EXPECT_TRUE(down[1]);
  EXPECT_TRUE(queue.pending());
  queue.nextFrame(down);
  EXPECT_FALSE(down[0]);
  EXPECT_TRUE(down[1]);
  EXPECT_FALSE(queue.pending());
  queue.nextFrame(down);  // nothing new: as they were
  EXPECT_FALSE(down[0]);
  EXPECT_TRUE(down[1]);
  queue.push(7, true);  // not one of ImGui's buttons
  EXPECT_FALSE(queue.pending());
}

TEST(ImGuiInput, ThePanelsFontHasTheEllipsisAndTheSignsTheTextsUse) {
  if (!std::filesystem::exists("/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf")) {
    if (std::getenv("CI"))
      FAIL() << "fonts-dejavu-core is missing (scripts/install-deps.sh installs it), and CI is set";
    GTEST_SKIP() << "DejaVu Sans is not installed";
  }
  ImGuiLayer layer([] {});
  for (unsigned c : {0x2026u, 0x2013u, 0xD7u, 0xB0u, 0x2192u, 0x2265u}) EXPECT_TRUE(layer.fontHas(c)) << std::hex << c;
  EXPECT_TRUE(layer.fontHas('A'));
  EXPECT_FALSE(layer.fontHas(0x4E2Du));  // not asked for: CJK
}

}  // namespace
}  // namespace osteon::studio_app
