#pragma once
// Tracker timelines as JSON (.timeline.json), for the simulated tracker:
//
//   {"osteon_timeline": 1,
//    "keys": [{"t": 0.0, "stylus": {"position_mm": [0, 0, 300]}, "head": {"position_mm": [0, 0, 600]}},
//             {"t": 1.5, "stylus": {"position_mm": [10, 0, 280], "rotation": [[1,0,0],[0,1,0],[0,0,1]]},
//              "big_button": 1.0, "small_button": false}]}
//
// Poses are in display space (mm); a rotation is row-major and proper.

#include <filesystem>
#include <string>
#include <vector>

#include "common/Expected.h"
#include "device/TrackerTimeline.h"

namespace osteon::formats {

// Keys in increasing time; errors name the file and the key.
Expected<std::vector<device::TimelineKey>> parseTimeline(const std::string& json_text, const std::string& file);
Expected<std::vector<device::TimelineKey>> readTimeline(const std::filesystem::path& path);

}  // namespace osteon::formats
