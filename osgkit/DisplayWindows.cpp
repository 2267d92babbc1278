#include "osgkit/DisplayWindows.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>

#include <osg/Notify>

#include "osgkit/InteractiveBoneGraph.h"

namespace osteon::osgkit {
namespace {

// Each frame, after the trackball has placed the scene: this screen's centre eye.
struct ScreenCameraUpdate : osg::View::Slave::UpdateSlaveCallback {
  ScreenCameraUpdate(HeadTrackedDisplay& d, size_t s) : display(&d), screen(s) {}
  void updateSlave(osg::View&, osg::View::Slave& slave) override { display->applyTo(*slave._camera, screen); }
  osg::ref_ptr<HeadTrackedDisplay> display;
  size_t screen;
};

}  // namespace

std::filesystem::path screenshotPath(const std::filesystem::path& screenshot, const std::string& window,
                                     size_t window_count) {
  if (window_count <= 1) return screenshot;
  std::string name = window;  // a file name part: no folders, no spaces
  std::replace_if(
      name.begin(), name.end(), [](char c) { return !std::isalnum(static_cast<unsigned char>(c)) && c != '-'; }, '_');
  return screenshot.parent_path() / (screenshot.stem().string() + "-" + name + screenshot.extension().string());
}

Expected<std::string> writeWindowScreenshots(const std::vector<DisplayWindow>& windows,
                                             const std::filesystem::path& screenshot) {
  std::string wrote;
  for (const DisplayWindow& w : windows) {
    if (!w.capture->captured())
      return internalError("window '" + w.name + "': the rendered frame could not be read back");
    const auto path = screenshotPath(screenshot, w.name, windows.size());
    if (Status s = writeImage(*w.capture->image(), path); !s) return s.error();
    wrote += (wrote.empty() ? "" : ", ") + path.string();
  }
  return wrote;
}

Expected<osg::ref_ptr<osg::GraphicsContext>> openWindow(const device::WindowConfig& window, bool quad_buffer,
                                                        bool headless) {
  osg::ref_ptr<osg::GraphicsContext::Traits> traits = new osg::GraphicsContext::Traits;
  traits->readDISPLAY();
  if (traits->displayNum < 0) traits->displayNum = 0;
  traits->screenNum = window.screen;
  traits->x = window.x;
  traits->y = window.y;
  traits->width = window.width;
  traits->height = window.height;
  traits->windowDecoration = window.decoration && !headless;
  const std::string x_display =
      traits->hostName + ":" + std::to_string(traits->displayNum) + "." + std::to_string(window.screen);
  if (window.fullscreen) {
    osg::GraphicsContext::WindowingSystemInterface* wsi = osg::GraphicsContext::getWindowingSystemInterface();
    unsigned width = 0, height = 0;
    if (wsi) wsi->getScreenResolution(*traits, width, height);
    if (width == 0 || height == 0)
      return badInput("window '" + window.name + "': cannot read the size of X screen " + x_display +
                      " for fullscreen (no such screen?)");
    traits->x = traits->y = 0;
    traits->width = static_cast<int>(width);
    traits->height = static_cast<int>(height);
    traits->windowDecoration = false;
  }
  traits->doubleBuffer = true;
  traits->windowName = "Osteon: " + window.name;
  traits->quadBufferStereo = quad_buffer;
  traits->stencil = 8;  // the interleaved and checkerboard modes mask eyes with the stencil
  // OSG reports a refused visual as many lines of X11 error detail; the one line below says it.
  const osg::NotifySeverity level = osg::getNotifyLevel();
  osg::setNotifyLevel(osg::FATAL);
  osg::ref_ptr<osg::GraphicsContext> context = osg::GraphicsContext::createGraphicsContext(traits.get());
  osg::setNotifyLevel(level);
  if (!context)
    return badInput(
        "cannot open window '" + window.name + "' on X display '" + x_display + "'" +
        (std::getenv("DISPLAY")
             ? std::string(quad_buffer ? " (it offers no quad-buffer stereo visual: choose another --stereo mode)" : "")
             : " (no X server? run under xvfb-run for headless use)"));
  return context;
}

Expected<std::vector<DisplayWindow>> openDisplayWindows(osgViewer::Viewer& viewer, HeadTrackedDisplay& display,
                                                        const DisplayOptions& options) {
  const device::DisplayConfig& config = display.config();
  std::vector<DisplayWindow> windows;
  for (const device::WindowConfig& w : config.windows) {
    auto context = openWindow(w, options.life_size && config.stereo == StereoMode::QuadBuffer, options.headless);
    if (!context) return context.error();
    const osg::GraphicsContext::Traits* traits = (*context)->getTraits();
    windows.push_back({w.name, *context, traits->width, traits->height, new ScreenCapture});
  }
  if (options.life_size) configureStereo(config);
  std::vector<osg::Camera*> last_in_window(windows.size(), nullptr);
  for (size_t s = 0; s < config.screens.size(); ++s) {
    const device::ScreenConfig& screen = config.screens[s];
    DisplayWindow& window = windows[screen.window];
    osg::ref_ptr<osg::Camera> camera = s == 0 ? viewer.getCamera() : new osg::Camera;
    camera->setGraphicsContext(window.context.get());
    const device::ViewportFraction& v = screen.viewport;
    const int x = static_cast<int>(std::lround(v.x * window.width)),
              y = static_cast<int>(std::lround(v.y * window.height));
    camera->setViewport(new osg::Viewport(x, y, std::lround((v.x + v.width) * window.width) - x,
                                          std::lround((v.y + v.height) * window.height) - y));
    camera->setClearColor(options.background);
    const GLenum buffer = window.context->getTraits()->doubleBuffer ? GL_BACK : GL_FRONT;
    camera->setDrawBuffer(buffer);
    camera->setReadBuffer(buffer);
    camera->setRenderOrder(osg::Camera::NESTED_RENDER, static_cast<int>(s));  // screens in a window drawn in order
    if (s > 0) {
      // The text overlay stays on the first screen (stereo culls with the per-eye masks).
      camera->setCullMask(~kHudMask);
      camera->setCullMaskLeft(~kHudMask);
      camera->setCullMaskRight(~kHudMask);
      viewer.addSlave(camera.get(), osg::Matrixd(), osg::Matrixd(), true);
      viewer.getSlave(viewer.getNumSlaves() - 1)._updateSlaveCallback = new ScreenCameraUpdate(display, s);
    }
    if (options.life_size) useTrackedEyes(*camera, display, s);
    last_in_window[screen.window] = camera.get();
  }
  for (size_t w = 0; w < windows.size(); ++w)  // validateDisplay: every window shows a screen
    last_in_window[w]->setFinalDrawCallback(windows[w].capture);
  return windows;
}

}  // namespace osteon::osgkit
