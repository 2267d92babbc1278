#pragma once
// Runs the viewer over loaded bones: interactively in a window, or headless for
// one screenshot (render, read back, write, exit).

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "common/Expected.h"
#include "common/TriangleMesh.h"
#include "HeadTrackedDisplay.h"

namespace osteon::viewer {

enum class ViewDirection { Anterior, Posterior, Left, Right, Superior, Inferior };
Expected<ViewDirection> parseViewDirection(const std::string& name);

struct ViewerOptions {
  std::filesystem::path scene_file;      // Ctrl+S / Ctrl+L
  bool load_scene = false;               // at start; interactively a missing file is created by Ctrl+S
  std::filesystem::path screenshot;      // non-empty: render once, write this image, exit
  int width = 1280, height = 800;        // window (and screenshot) size in pixels
  std::optional<std::string> select;     // bone selected at start
  ViewDirection view = ViewDirection::Anterior;  // where the camera looks from
  bool show_help = true;
  // Stereo and head tracking: with mono and no tracker the camera is a plain 30°
  // perspective; otherwise the display is life size on a screen of this geometry.
  StereoMode stereo = StereoMode::Mono;
  DisplayGeometry display;
  std::string tracker = "none";          // none, desktop, simulated:TIMELINE.json, dtrack:PORT, opentrack:PORT
  std::optional<double> tracker_time_s;  // poll the tracker at this time (headless timelines)
  std::optional<double> replay_s;        // screenshot: first play the tracker from 0 to this time, 60 Hz
  std::filesystem::path write_scene;     // screenshot: then save the bones' poses here
};

// The tracker a --tracker spec names, or null for "none". Errors name the spec.
Expected<std::unique_ptr<device::TrackerDevice>> openTracker(const std::string& spec, const DisplayGeometry& display);

// `info` receives lines for the user (timings, the distance table of a screenshot).
Status runViewer(const std::vector<TriangleMesh>& bones, const ViewerOptions& options,
                 const std::function<void(const std::string&)>& info);

}  // namespace osteon::viewer
