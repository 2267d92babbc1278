#pragma once
// A scene script run on the viewer's display: the bones as the viewer shows them
// (picking, moving, overlap in red, undo), the run's look over them (names,
// highlights, a distance, the caption, the step list), in a window or headless.
//
// In a window the user steps on with Enter (or the stylus's small button where a
// step waits for it), back with Backspace, and may handle the bones between steps
// as in `osteon view`: a check then judges the user's own placing. Headless the
// run goes as fast as it can: no waits, animations at once, screenshots written.

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "SceneBones.h"
#include "ViewerRun.h"
#include "common/Expected.h"
#include "scene/SceneRun.h"

namespace osteon::scene_app {

struct SceneRunOptions {
  viewer::ViewerOptions display;  // the display, stereo and tracker (its screenshot options unused)
  bool headless = false;
  std::filesystem::path output;  // screenshots and Ctrl+S's placements go here
};

struct SceneResult {
  std::vector<scene::CheckOutcome> outcomes;  // every check step's last verdict, in step order
  std::vector<std::string> screenshots;       // the files written
};

Expected<SceneResult> runScene(SceneBones bones, const formats::SceneScript& script, const SceneRunOptions& options,
                               const std::function<void(const std::string&)>& info);

// The step list as the overlay shows it: a marker on the current step, each
// check's verdict.
std::string stepList(const scene::SceneRun& run);

}  // namespace osteon::scene_app
