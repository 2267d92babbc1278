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
#include "osgkit/ScreenCapture.h"

namespace osteon::osgkit {

struct DisplayWindow {
  std::string name;
  osg::ref_ptr<osg::GraphicsContext> context;
  int width = 0, height = 0;            // pixels
  osg::ref_ptr<ScreenCapture> capture;  // on the camera drawn last in this window
};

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
