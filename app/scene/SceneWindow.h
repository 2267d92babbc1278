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
#include <optional>
#include <string>
#include <vector>

#include "SceneBones.h"
#include "ViewerRun.h"
#include "common/Expected.h"
#include "scene/SceneRun.h"

namespace osteon::scene_app {

struct SceneRunOptions {
  viewer::ViewerOptions display;  // the display, stereo and tracker (and the time to poll it at)
  bool headless = false;
  std::filesystem::path output;  // screenshots, saved placements and Ctrl+S's (OUTPUT/SCRIPT-NAME.scene.json) go here
  // What the overlay shows. Unset: the step list (help) as the script says, the
  // distance table in a window only. A help text replaces the step list.
  std::optional<std::string> help_text;
  std::optional<bool> show_help, show_table;
  bool print_distances = false;                     // the distance table with each screenshot's line
  std::optional<std::filesystem::path> placements;  // loaded at the start as Ctrl+L loads (with measurements)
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
