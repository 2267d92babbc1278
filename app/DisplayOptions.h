#pragma once
// The display options `osteon view` and `osteon studio` share (the studio hands
// them to its handling view): a display config file, or one monitor; the window
// size; stereo, eye distance and tracker over what the file says.

#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "common/Expected.h"
#include "viewer/ViewerRun.h"

namespace osteon::app {

struct DisplayCliOptions {
  std::optional<std::string> size;  // default 1280x800
  std::string display;              // a display config file
  std::optional<std::string> stereo, screen_mm, tracker, overlay_screen;
  std::optional<double> distance_mm, ipd_mm;
};

void addDisplayOptions(CLI::App& command, DisplayCliOptions& options);

// The display: a config file, or one monitor from --screen and --distance; then
// --stereo, --ipd and --tracker override what the file says. Errors name the option.
Status applyDisplayOptions(const DisplayCliOptions& cli, viewer::ViewerOptions& options);

}  // namespace osteon::app
