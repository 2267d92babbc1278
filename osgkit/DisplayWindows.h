#pragma once
// The windows of a display config, and one camera per screen in them. The
// viewer's own camera shows the first screen (mouse picking and the text overlay
// use it); each further screen gets a slave camera that shares the scene and, each
// frame, takes its view and off-axis projection from the same head. Several
// screens may share a window (each in its viewport) or have windows of their own,
// on any X screen.

#include <filesystem>
#include <string>
#include <vector>

#include <osgViewer/Viewer>

#include "common/Expected.h"
#include "osgkit/HeadTrackedDisplay.h"
#include "osgkit/Hud.h"
#include "osgkit/ScreenCapture.h"

namespace osteon::osgkit {

struct DisplayWindow {
  std::string name;
  osg::ref_ptr<osg::GraphicsContext> context;
  int width = 0, height = 0;            // pixels
  osg::ref_ptr<ScreenCapture> capture;  // on the camera drawn last in this window
  // Life size, each screen's pixels keep its physical aspect: a viewport of
  // another shape is letterboxed. One line per screen so drawn, saying the window
  // size that would show it whole ("" when none was).
  std::string letterbox_note;
};

// Screen s's name label (makeScreenLabels) is drawn by its camera alone.
inline constexpr unsigned kScreenLabelMask = 0xff00;
inline constexpr unsigned screenLabelMask(size_t screen) { return 0x100u << (screen % 8); }

// The screen the text overlay is drawn on (DisplayConfig::overlay_screen).
size_t overlayScreen(const device::DisplayConfig& config);
// The camera that shows `screen`: the viewer's own for the first, its slaves in order.
osg::Camera* screenCamera(osgViewer::Viewer& viewer, size_t screen);
// Each screen's name at its top edge, for a desktop preview of several screens
// (no window fullscreen: a CAVE's walls side by side); null otherwise. Add it to
// the scene's root; after openDisplayWindows (each label takes its screen's viewport).
osg::ref_ptr<osg::Node> makeScreenLabels(osgViewer::Viewer& viewer, const device::DisplayConfig& config);

// After openDisplayWindows: the overlay sized to its screen's viewport, and the
// screens' labels under `root` when they are previewed side by side. Returns the
// windows' letterbox notes (empty when every screen is drawn whole).
std::string placeOverlay(osgViewer::Viewer& viewer, const device::DisplayConfig& config,
                         const std::vector<DisplayWindow>& windows, Hud& hud, osg::Group& root);

struct DisplayOptions {
  bool life_size = true;  // false: one screen, a plain perspective camera (no head, no stereo)
  bool headless = false;  // a screenshot: no decorations
  osg::Vec4 background{0.12f, 0.13f, 0.16f, 1};
};

// One window, as a display config describes it; `headless` drops its decoration.
// Errors name the window and the X display.
Expected<osg::ref_ptr<osg::GraphicsContext>> openWindow(const device::WindowConfig& window, bool quad_buffer,
                                                        bool headless);

// Where a screenshot of `window` goes: `screenshot` itself with one window, else
// "<stem>-<window name><extension>" beside it.
std::filesystem::path screenshotPath(const std::filesystem::path& screenshot, const std::string& window,
                                     size_t window_count);

// Each window's frame as its capture read it back, written to screenshotPath();
// the paths written, comma-separated. Call after a frame drawn with the captures armed.
Expected<std::string> writeWindowScreenshots(const std::vector<DisplayWindow>& windows,
                                             const std::filesystem::path& screenshot);

// Opens every window and sets up the cameras; call before viewer.realize().
// Errors name the window ("cannot open window 'left' on X display ':0.1' …").
Expected<std::vector<DisplayWindow>> openDisplayWindows(osgViewer::Viewer& viewer, HeadTrackedDisplay& display,
                                                        const DisplayOptions& options);

}  // namespace osteon::osgkit
