#include "StereoSeedWindow.h"

#include <algorithm>
#include <chrono>
#include <thread>

#include <osgGA/GUIEventHandler>
#include <osgViewer/Viewer>
#include <osgViewer/ViewerEventHandlers>

#include "BackgroundMesher.h"
#include "StereoSeedScene.h"
#include "StylusSeedTool.h"
#include "device/TrackerFactory.h"
#include "formats/TimelineFile.h"
#include "osgkit/DesktopTrackerInput.h"
#include "osgkit/DisplayWindows.h"
#include "osgkit/Hud.h"
#include "osgkit/ScreenCapture.h"
#include "osgkit/SliceQuads.h"

namespace osteon::studio_app {
namespace {

using osgGA::GUIEventAdapter;

constexpr double kReplayStepS = 1.0 / 60;
constexpr int kWarmUpFrames = 2;  // fonts and buffers are built on the first frames

// The view's keys; the stylus is StylusSeedTool's, the mouse the trackball's.
class StereoSeedKeys : public osgGA::GUIEventHandler {
 public:
  StereoSeedKeys(StudioController& controller, osgkit::Hud& hud) : controller_(controller), hud_(hud) {}
  bool quit() const { return quit_; }

  bool handle(const GUIEventAdapter& event, osgGA::GUIActionAdapter&) override {
    if (event.getEventType() != GUIEventAdapter::KEYDOWN) return false;
    const bool ctrl = (event.getModKeyMask() & GUIEventAdapter::MODKEY_CTRL) != 0;
    const int key = event.getUnmodifiedKey();
    if (ctrl && key == 's') {
      if (!controller_.busy()) controller_.saveAll();
      return true;
    }
    if (ctrl && (key == 'z' || key == 'y')) {
      const bool shift = (event.getModKeyMask() & GUIEventAdapter::MODKEY_SHIFT) != 0;
      const bool redo = key == 'y' || shift;
      controller_.request(
          formats::makeAction(redo ? formats::StudioActionKind::Redo : formats::StudioActionKind::Undo));
      return true;
    }
    switch (key) {
      case GUIEventAdapter::KEY_Escape:
        quit_ = true;
        return true;
      case GUIEventAdapter::KEY_Page_Up:
      case GUIEventAdapter::KEY_Page_Down:
        return step(osgkit::SliceAxis::Axial, key == GUIEventAdapter::KEY_Page_Up ? 1 : -1);
      case GUIEventAdapter::KEY_Up:
      case GUIEventAdapter::KEY_Down:
        return step(osgkit::SliceAxis::Coronal, key == GUIEventAdapter::KEY_Up ? 1 : -1);
      case GUIEventAdapter::KEY_Left:
      case GUIEventAdapter::KEY_Right:
        return step(osgkit::SliceAxis::Sagittal, key == GUIEventAdapter::KEY_Right ? 1 : -1);
      case GUIEventAdapter::KEY_Tab:
        nextBone();
        return true;
      case 'h':
        hud_.setHelpVisible(!hud_.helpVisible());
        return true;
      default:
        return false;
    }
  }

 private:
  bool step(osgkit::SliceAxis axis, int steps) {
    if (controller_.busy()) return true;
    controller_.view().stepSlice(axis, steps, controller_.session().ct().smoothed.geometry);
    controller_.viewChanged();
    return true;
  }
  void nextBone() {
    if (controller_.busy()) return;
    const std::vector<std::string> names = controller_.boneNames();
    auto at = std::find(names.begin(), names.end(), controller_.currentBone());
    controller_.setCurrentBone(at == names.end() || at + 1 == names.end() ? names.front() : *(at + 1));
    controller_.say("new seeds go to " + controller_.currentBone());
  }

  StudioController& controller_;
  osgkit::Hud& hud_;
  bool quit_ = false;
};

}  // namespace

const std::string& stereoSeedHelpText() {
  static const std::string text =
      "Stylus\n"
      "  big button          a seed at the tip on the nearest slice plane (tip green: on a plane)\n"
      "  small button        the seed at the tip: candidate -> accepted -> discarded\n"
      "  (--tracker desktop: the mouse is the stylus, G and N its buttons, Alt+wheel its depth)\n"
      "Keys\n"
      "  PgUp / PgDn         the axial plane up / down a slice\n"
      "  Up / Down           the coronal plane      Left / Right  the sagittal plane\n"
      "  Tab                 the next bone for new seeds\n"
      "  Ctrl+Z / Ctrl+Y     undo / redo      Ctrl+S  save labels, seeds and session\n"
      "  mouse drag          turn the scene     Space  home\n"
      "  h  this help        Esc  back to the studio";
  return text;
}

namespace {

// The display's tracker; a desktop stylus's tip on the screen-facing plane through the
// volume's centre, where the three slice planes cross (the viewer's default holds it
// in front, to grab).
Expected<std::unique_ptr<device::TrackerDevice>> openStylusTracker(const device::DisplayConfig& d) {
  auto tracker = device::openTracker(d, formats::readTimeline);
  if (!tracker) return tracker.error();
  auto* desktop = dynamic_cast<device::DesktopTracker*>(tracker->get());
  if (desktop && !d.tracker.stylus_depth_mm)
    desktop->changeDepth(d.headToFirstScreen() - d.sceneDistance() - d.stylusDepth());
  return tracker;
}

// Life size, the volume's centre on the screen, seen as the studio's 3D view first
// shows it (from the front, the patient's left and above): all three planes face the eyes.
osg::ref_ptr<osgkit::HeadTrackedManipulator> homedManipulator(osgkit::HeadTrackedDisplay& display,
                                                              const VolumeGeometry& geometry) {
  osg::ref_ptr<osgkit::HeadTrackedManipulator> manipulator = new osgkit::HeadTrackedManipulator(display);
  const osg::Vec3d centre = osgkit::volumeBounds(geometry).center();
  osg::Vec3d towards_eye(0.55, -1, 0.45);
  towards_eye.normalize();
  manipulator->setHomePosition(centre + towards_eye * display.config().sceneDistance(), centre, {0, 0, 1});
  return manipulator;
}

// Headless: the tracker played to the replay's end, the frames drawn until nothing is
// pending (the picture shows the bones, as the window would soon), then every window written.
Expected<std::string> replayAndCapture(osgkit::HeadTrackedDisplay& display, std::vector<osgkit::DisplayWindow>& windows,
                                       const StereoSeedOptions& options, const std::function<void(double)>& frame,
                                       const std::function<bool()>& pending) {
  for (double t = 0; t <= options.replay_s + kReplayStepS / 2; t += kReplayStepS) {
    display.pollAt(t);
    frame(t);
  }
  const double end_s = options.replay_s;
  while (pending()) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    frame(end_s);
  }
  for (int f = 0; f < kWarmUpFrames; ++f) frame(end_s);
  for (osgkit::DisplayWindow& w : windows) w.capture->arm();
  frame(end_s);
  return osgkit::writeWindowScreenshots(windows, options.screenshot);
}

}  // namespace

Status runStereoSeedView(StudioController& controller, const StereoSeedOptions& options,
                         const std::function<void(const std::string&)>& info) {
  if (controller.busy()) return badInput("the stereo seed view: the session is busy");
  const bool headless = !options.screenshot.empty();
  const studio::StudioSession& session = controller.session();
  const VolumeGeometry& geometry = session.ct().smoothed.geometry;

  auto tracker = openStylusTracker(options.display);
  if (!tracker) return tracker.error();
  auto* desktop = dynamic_cast<device::DesktopTracker*>(tracker->get());  // owned by the display below
  osg::ref_ptr<osgkit::HeadTrackedDisplay> display =
      new osgkit::HeadTrackedDisplay(options.display, std::move(*tracker));

  StereoSeedScene scene(geometry);
  StylusSeedTool stylus(controller);
  BackgroundMesher mesher(geometry);
  osgkit::Hud hud({}, stereoSeedHelpText());
  hud.setHelpVisible(!headless);
  osg::ref_ptr<osg::Group> root = new osg::Group;
  root->addChild(scene.root());
  root->addChild(stylus.cursor());
  root->addChild(hud.camera());

  osgViewer::Viewer viewer;
  viewer.setThreadingModel(osgViewer::Viewer::SingleThreaded);
  viewer.setKeyEventSetsDone(0);  // Esc is the view's: back to the studio
  auto windows = osgkit::openDisplayWindows(viewer, *display, {true, headless});
  if (!windows) return windows.error();
  osg::Camera* camera = viewer.getCamera();
  if (const std::string notes = osgkit::placeOverlay(viewer, display->config(), *windows, hud, *root); !notes.empty())
    info(notes);
  viewer.setSceneData(root);
  viewer.setCameraManipulator(homedManipulator(*display, geometry));
  osg::ref_ptr<StereoSeedKeys> keys = new StereoSeedKeys(controller, hud);
  viewer.addEventHandler(keys);
  if (desktop) viewer.addEventHandler(new osgkit::DesktopTrackerInput(*desktop, camera));
  viewer.addEventHandler(new osgViewer::WindowSizeHandler);
  viewer.realize();
  if (!viewer.isRealized()) return badInput("cannot start OpenGL rendering in the stereo seed view's windows");

  controller.showAllAgain();
  if (!display->tracked())
    controller.say("no tracker: give --tracker (desktop: the mouse is the stylus) to place seeds with a stylus");
  const auto start = std::chrono::steady_clock::now();
  // One frame: the tracker at time_s moves the head and the stylus, whose presses
  // become the session's actions; then what changed is drawn again.
  auto frame = [&](double time_s) {
    display->poll(time_s);
    stylus.update(display->deviceState(), display->displayToWorld());
    controller.poll();
    if (!controller.busy()) {
      if (controller.takeSlicesChanged()) scene.showSlices(controller.view(), session);
      if (controller.takeLabelsChanged()) mesher.request(session.labels());
    }
    if (auto made = mesher.take()) {
      if (*made)
        scene.showMeshes(**made);
      else
        controller.say("the bones: " + made->error().message);
    }
    hud.showStatus(controller.currentBone() + ": " + controller.status());
    if (display->tracked()) hud.showTracker(display->trackerStatus());
    viewer.frame(time_s);
  };

  if (!headless) {
    info("stereo seed view open: the stylus places seeds; h shows the keys, Esc goes back to the studio");
    while (!viewer.done() && !keys->quit()) {
      frame(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
      std::this_thread::sleep_for(std::chrono::milliseconds(viewer.checkEvents() ? 1 : 16));
    }
    return {};
  }

  auto wrote = replayAndCapture(*display, *windows, options, frame, [&] { return mesher.busy() || controller.busy(); });
  if (!wrote) return wrote.error();
  info("stereo seed view: " + std::to_string(scene.seedsShown()) + " seeds shown; wrote " + *wrote);
  return {};
}

}  // namespace osteon::studio_app
