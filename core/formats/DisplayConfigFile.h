#pragma once
// Display config files (YAML): the screens, windows, stereo mode, eyes and tracker
// of a set-up, for `osteon view --display FILE`. config/displays/ has a desktop
// monitor, a stereo monitor with a tracker, and a four-wall CAVE, each commented.
//
//   osteon_display: 1
//   stereo: quad-buffer
//   interpupillary_mm: 64
//   head_mm: [0, 0, 650]            # the eyes' midpoint when nothing tracks the head
//   scene_distance_mm: 650          # optional: scene centre this far in front of head_mm
//   tracker: {type: dtrack, port: 5000, head_body_id: 0, stylus_flystick_id: 0,
//             tracker_to_display: {rotation: [[1,0,0],[0,1,0],[0,0,1]], translation_mm: [0,-200,0]}}
//   windows: [{name: main, screen: 0, fullscreen: true}]
//   screens:
//     - {name: monitor, window: main, viewport: [0, 0, 1, 1],
//        lower_left_mm: [-260, -162.5, 0], lower_right_mm: [260, -162.5, 0], upper_left_mm: [-260, 162.5, 0]}
//
// Unknown keys are refused (a typo must not pass silently). A simulated tracker's
// timeline is relative to the file's folder.

#include <filesystem>
#include <string>

#include "common/Expected.h"
#include "device/DisplayConfig.h"

namespace osteon::formats {

// Errors: "<file>:<line>: <key>: <problem>" (or without a line where none applies).
Expected<device::DisplayConfig> parseDisplayConfig(const std::string& yaml_text, const std::string& file,
                                                   const std::filesystem::path& folder);
Expected<device::DisplayConfig> readDisplayConfig(const std::filesystem::path& path);

}  // namespace osteon::formats
