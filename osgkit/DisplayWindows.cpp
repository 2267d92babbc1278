#include "osgkit/DisplayWindows.h"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <thread>

#include <osg/Geode>
#include <osg/Notify>
#include <osgText/Text>

#include "common/Text.h"
#include "osgkit/InteractiveBoneGraph.h"
#include "osgkit/ViewerFont.h"

namespace osteon::osgkit {
namespace {

// Each frame, after the trackball has placed the scene: this screen's centre eye.
struct ScreenCameraUpdate : osg::View::Slave::UpdateSlaveCallback {
  ScreenCameraUpdate(HeadTrackedDisplay& d, size_t s) : display(&d), screen(s) {}
  void updateSlave(osg::View&, osg::View::Slave& slave) override { display->applyTo(*slave._camera, screen); }
  osg::ref_ptr<HeadTrackedDisplay> display;
  size_t screen;
};

// The viewport's largest centred part in the screen's physical aspect; the note
// says what was cut and the window size (same width) that needs no bars.
osg::ref_ptr<osg::Viewport> letterboxed(int x, int y, int w, int h, const device::ScreenConfig& screen,
                                        const device::WindowConfig& window, int window_width, std::string& note) {
  const device::ScreenRect& c = screen.corners;
  const double aspect = norm(c.lower_right - c.lower_left) / norm(c.upper_left - c.lower_left);
  const double shown = static_cast<double>(w) / h;
  if (std::abs(shown / aspect - 1) < 0.01) return new osg::Viewport(x, y, w, h);
  int nw = w, nh = h;
  if (shown > aspect)
    nw = static_cast<int>(std::lround(h * aspect));
  else
    nh = static_cast<int>(std::lround(w / aspect));
  const int whole_height =
      static_cast<int>(std::lround(window_width * screen.viewport.width / aspect / screen.viewport.height));
  note += "screen '" + screen.name + "': " + std::to_string(w) + "×" + std::to_string(h) + " px for " +
          formatNumber(norm(c.lower_right - c.lower_left)) + "×" + formatNumber(norm(c.upper_left - c.lower_left)) +
          " mm, drawn " + std::to_string(nw) + "×" + std::to_string(nh) + " (letterboxed; window '" + window.name +
          "' at " + std::to_string(window_width) + "×" + std::to_string(whole_height) + " shows it whole)\n";
  return new osg::Viewport(x + (w - nw) / 2, y + (h - nh) / 2, nw, nh);
}

}  // namespace

size_t overlayScreen(const device::DisplayConfig& config) {
  for (size_t s = 0; s < config.screens.size(); ++s)
    if (config.screens[s].name == config.overlay_screen) return s;
  return 0;
}

osg::Camera* screenCamera(osgViewer::Viewer& viewer, size_t screen) {
  return screen == 0 ? viewer.getCamera() : viewer.getSlave(static_cast<unsigned>(screen - 1))._camera.get();
}

osg::ref_ptr<osg::Node> makeScreenLabels(osgViewer::Viewer& viewer, const device::DisplayConfig& config) {
  const bool preview =
      config.screens.size() > 1 && std::none_of(config.windows.begin(), config.windows.end(),
                                                [](const device::WindowConfig& w) { return w.fullscreen; });
  if (!preview) return nullptr;
  osg::ref_ptr<osg::Group> labels = new osg::Group;
  for (size_t s = 0; s < config.screens.size(); ++s) {
    // Its own camera over its screen's viewport, one unit per pixel.
    const osg::Viewport& viewport = *screenCamera(viewer, s)->getViewport();
    osg::ref_ptr<osg::Camera> camera = new osg::Camera;
    camera->setViewport(new osg::Viewport(viewport));
    camera->setReferenceFrame(osg::Transform::ABSOLUTE_RF);
    camera->setRenderOrder(osg::Camera::POST_RENDER);
    camera->setClearMask(0);
    camera->setAllowEventFocus(false);
    camera->setProjectionMatrixAsOrtho2D(0, viewport.width(), 0, viewport.height());
    camera->setViewMatrix(osg::Matrix::identity());
    camera->setNodeMask(screenLabelMask(s));
    camera->getOrCreateStateSet()->setMode(GL_LIGHTING, osg::StateAttribute::OFF);
    camera->getOrCreateStateSet()->setMode(GL_DEPTH_TEST, osg::StateAttribute::OFF);
    osg::ref_ptr<osgText::Text> text = makeText(16, osg::Vec4(0.6f, 0.75f, 0.9f, 1));
    text->setText(config.screens[s].name);
    text->setAlignment(osgText::Text::CENTER_TOP);
    text->setCharacterSizeMode(osgText::Text::OBJECT_COORDS);
    text->setPosition({static_cast<float>(viewport.width() / 2), static_cast<float>(viewport.height() - 4), 0});
    text->setBackdropType(osgText::Text::OUTLINE);
    osg::ref_ptr<osg::Geode> geode = new osg::Geode;
    geode->addDrawable(text);
    camera->addChild(geode);
    labels->addChild(camera);
  }
  return labels;
}

std::string placeOverlay(osgViewer::Viewer& viewer, const device::DisplayConfig& config,
                         const std::vector<DisplayWindow>& windows, Hud& hud, osg::Group& root) {
  const osg::Viewport* shown = screenCamera(viewer, overlayScreen(config))->getViewport();
  hud.resize(static_cast<int>(shown->width()), static_cast<int>(shown->height()));
  if (osg::ref_ptr<osg::Node> labels = makeScreenLabels(viewer, config)) root.addChild(labels);
  std::string notes;
  for (const DisplayWindow& w : windows) notes += w.letterbox_note;
  if (!notes.empty()) notes.pop_back();
  return notes;
}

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
  } else if (!headless) {
    // A window larger than its screen would lose its bottom (the studio's status
    // line) off the screen: it is fitted, leaving room for the title bar.
    osg::GraphicsContext::WindowingSystemInterface* wsi = osg::GraphicsContext::getWindowingSystemInterface();
    unsigned width = 0, height = 0;
    if (wsi) wsi->getScreenResolution(*traits, width, height);
    if (width > 0 && traits->width > static_cast<int>(width)) traits->width = static_cast<int>(width) - 16;
    if (height > 0 && traits->height > static_cast<int>(height)) traits->height = static_cast<int>(height) - 64;
  }
  traits->doubleBuffer = true;
  traits->windowName = "Osteon: " + window.name;
  traits->quadBufferStereo = quad_buffer;
  traits->stencil = 8;  // the interleaved and checkerboard modes mask eyes with the stencil
  // OSG reports a refused visual as many lines of X11 error detail; the one line below says it.
  const osg::NotifySeverity level = osg::getNotifyLevel();
  osg::setNotifyLevel(osg::FATAL);
  osg::ref_ptr<osg::GraphicsContext> context = osg::GraphicsContext::createGraphicsContext(traits.get());
  // An X server busy with other GL clients has refused a window once in a while
  // (a sanitized CI run: one of 21 window tests, cause not found); two more tries
  // a moment apart before saying so.
  for (int retry = 0; !context && retry < 2 && std::getenv("DISPLAY"); ++retry) {
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    context = osg::GraphicsContext::createGraphicsContext(traits.get());
  }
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
    windows.push_back({w.name, *context, traits->width, traits->height, new ScreenCapture, ""});
  }
  if (options.life_size) configureStereo(config);
  // Several screens around the head: the headlight at the eye, not along each screen's
  // normal, so a bone seen on the floor is lit as it is on the front wall (a light
  // straight down left the sides of a shaft seen on the floor black).
  if (config.screens.size() > 1) viewer.getLight()->setPosition(osg::Vec4(0, 0, 0, 1));
  std::vector<osg::Camera*> last_in_window(windows.size(), nullptr);
  for (size_t s = 0; s < config.screens.size(); ++s) {
    const device::ScreenConfig& screen = config.screens[s];
    DisplayWindow& window = windows[screen.window];
    osg::ref_ptr<osg::Camera> camera = s == 0 ? viewer.getCamera() : new osg::Camera;
    camera->setGraphicsContext(window.context.get());
    const device::ViewportFraction& v = screen.viewport;
    const int x = static_cast<int>(std::lround(v.x * window.width)),
              y = static_cast<int>(std::lround(v.y * window.height));
    const int w = static_cast<int>(std::lround((v.x + v.width) * window.width)) - x,
              h = static_cast<int>(std::lround((v.y + v.height) * window.height)) - y;
    camera->setViewport(options.life_size ? letterboxed(x, y, w, h, screen, config.windows[screen.window], window.width,
                                                        window.letterbox_note)
                                          : osg::ref_ptr<osg::Viewport>(new osg::Viewport(x, y, w, h)));
    camera->setClearColor(options.background);
    const GLenum buffer = window.context->getTraits()->doubleBuffer ? GL_BACK : GL_FRONT;
    camera->setDrawBuffer(buffer);
    camera->setReadBuffer(buffer);
    camera->setRenderOrder(osg::Camera::NESTED_RENDER, static_cast<int>(s));  // screens in a window drawn in order
    // The text overlay on one screen only, each screen's label on its own (stereo
    // culls with the per-eye masks).
    const unsigned mask =
        (~(kHudMask | kScreenLabelMask)) | (s == overlayScreen(config) ? kHudMask : 0u) | screenLabelMask(s);
    camera->setCullMask(mask);
    camera->setCullMaskLeft(mask);
    camera->setCullMaskRight(mask);
    if (s > 0) {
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
