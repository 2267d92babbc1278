#pragma once
// The physical set-up the viewer drives, as a display config file describes it
// (io/DisplayConfigFile.h): the screens (one monitor, or the walls of a CAVE),
// the windows and viewports that show them, the stereo mode, the viewer's eyes
// and the tracker with its calibration. Display space: one frame for all of it,
// mm, y up; for a monitor its centre is the origin and z points at the viewer.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "common/Expected.h"
#include "common/Pose.h"
#include "device/OffAxisProjection.h"

namespace osteon::device {

enum class StereoMode {
  Mono,
  QuadBuffer,
  Anaglyph,
  SideBySide,
  TopBottom,
  RowInterleaved,
  ColumnInterleaved,
  Checkerboard
};
std::optional<StereoMode> parseStereoMode(const std::string& name);
const char* stereoModeNames();  // "mono, quad-buffer, …" for help and errors

struct TrackerConfig {
  std::string type = "none";       // a back-end's name (device/TrackerBackends.h)
  std::filesystem::path timeline;  // simulated: the .timeline.json it plays
  uint16_t port = 5000;            // dtrack, opentrack: UDP port
  double lost_after_s = 0.5;       // network: silent this long = lost
  // network: calibration, tracker space → display space. Unset (calibrated false):
  // DTrack2 as the identity; opentrack, whose zero is the user's rest pose, as a
  // shift to head_mm, so that its zero is the rest head in front of the screen.
  Pose tracker_to_display;
  bool calibrated = false;     // tracker_to_display was given
  int head_body_id = 0;        // dtrack: the glasses' body …
  int stylus_flystick_id = 0;  // … and the Flystick that is the stylus
  // desktop: the stylus plane, this far in front of the first screen; unset: 150 mm
  // nearer than the scene's centre, so the ray reaches the bones from in front.
  std::optional<double> stylus_depth_mm;
};

struct WindowConfig {
  std::string name;
  int screen = 0;  // X screen number (DISPLAY :0.N)
  int x = 40, y = 40, width = 1280, height = 800;
  bool fullscreen = false;  // cover the whole X screen; x, y, width and height are then ignored
  bool decoration = true;
};

// A part of a window, as fractions of its size from its lower-left corner.
struct ViewportFraction {
  double x = 0, y = 0, width = 1, height = 1;
};

struct ScreenConfig {
  std::string name;
  ScreenRect corners;  // display space, mm, as seen from in front
  size_t window = 0;   // index into DisplayConfig::windows
  ViewportFraction viewport;
};

struct DisplayConfig {
  StereoMode stereo = StereoMode::Mono;
  double interpupillary_mm = 64;
  Vec3 head_mm{0, 0, 600};  // the eyes' midpoint when nothing tracks the head
  // The scene's centre starts this far in front of head_mm, along display −z;
  // unset: on the first screen's plane.
  std::optional<double> scene_distance_mm;
  TrackerConfig tracker;
  std::vector<WindowConfig> windows;
  std::vector<ScreenConfig> screens;  // the first one is where the mouse works and, by default, the overlay is drawn
  std::string overlay_screen;         // the screen the text overlay is drawn on, by name; empty: the first

  double headToFirstScreen() const;  // mm, from head_mm to the first screen's plane
  double sceneDistance() const;
  double stylusDepth() const;  // tracker.stylus_depth_mm or its default
};

// One monitor of this image size, centred on the origin in the z = 0 plane, the
// head `distance_mm` in front of it, in one window of `width_px` × `height_px`.
DisplayConfig singleScreenDisplay(double width_mm, double height_mm, double distance_mm, double interpupillary_mm,
                                  int width_px, int height_px);

// "screens[1] (left): …": a problem that makes the set-up unusable, or ok. Checks
// how the parts fit: rectangles, windows and viewports, the head in front of every
// screen, a simulated tracker's timeline. Value ranges are the reader's (with lines).
Status validateDisplay(const DisplayConfig& config);

}  // namespace osteon::device
