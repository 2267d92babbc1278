#include "ViewerRun.h"

#include <chrono>
#include <cmath>
#include <cstdlib>

#include <osgGA/TrackballManipulator>
#include <osgViewer/Viewer>
#include <osgViewer/ViewerEventHandlers>

#include "BoneInteraction.h"
#include "Hud.h"
#include "InteractiveScene.h"
#include "ScreenCapture.h"
#include "DesktopTracker.h"
#include "StylusInteraction.h"
#include "io/SceneFile.h"
#include "common/Text.h"
#include "device/NetworkTracker.h"
#include "device/SimulatedTracker.h"
#include "io/TimelineFile.h"

namespace osteon::viewer {
namespace {

constexpr double kFieldOfViewDegrees = 30;
constexpr int kWarmUpFrames = 2;  // fonts and buffers are built on the first frames

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// The home camera: from `view`, the whole scene in sight, or its centre at
// `distance_mm` (a life-size display puts it on the screen plane).
void setHome(osgGA::TrackballManipulator& manipulator, const osg::BoundingSphere& bounds, ViewDirection view,
             std::optional<double> distance_mm) {
  osg::Vec3d towards_scene(0, 1, 0), up(0, 0, 1);  // LPS: anterior view looks along +y (posterior), head up
  switch (view) {
    case ViewDirection::Anterior: break;
    case ViewDirection::Posterior: towards_scene = {0, -1, 0}; break;
    case ViewDirection::Left: towards_scene = {-1, 0, 0}; break;   // from the patient's left (+x)
    case ViewDirection::Right: towards_scene = {1, 0, 0}; break;
    case ViewDirection::Superior: towards_scene = {0, 0, -1}; up = {0, -1, 0}; break;
    case ViewDirection::Inferior: towards_scene = {0, 0, 1}; up = {0, -1, 0}; break;
  }
  const double distance =
      distance_mm ? *distance_mm : bounds.radius() / std::sin(osg::DegreesToRadians(kFieldOfViewDegrees / 2)) * 1.05;
  manipulator.setHomePosition(bounds.center() - towards_scene * distance, bounds.center(), up);
}

Expected<osg::ref_ptr<osg::GraphicsContext>> openWindow(const ViewerOptions& options) {
  osg::ref_ptr<osg::GraphicsContext::Traits> traits = new osg::GraphicsContext::Traits;
  traits->x = 40;
  traits->y = 40;
  traits->width = options.width;
  traits->height = options.height;
  traits->windowDecoration = options.screenshot.empty();
  traits->doubleBuffer = true;
  traits->windowName = "Osteon";
  traits->quadBufferStereo = options.stereo == StereoMode::QuadBuffer;
  traits->stencil = 8;  // the interleaved and checkerboard modes mask eyes with the stencil
  traits->readDISPLAY();
  if (traits->displayNum < 0) traits->displayNum = 0;
  osg::ref_ptr<osg::GraphicsContext> context = osg::GraphicsContext::createGraphicsContext(traits.get());
  if (!context) {
    const char* display = std::getenv("DISPLAY");
    return badInput(std::string("cannot open an OpenGL window on display '") + (display ? display : "") +
                    "' (no X server? run under xvfb-run for headless use)");
  }
  return context;
}

}  // namespace

Expected<std::unique_ptr<device::TrackerDevice>> openTracker(const std::string& spec, const DisplayGeometry& display) {
  const size_t colon = spec.find(':');
  const std::string kind = toLower(spec.substr(0, colon)), arg = colon == std::string::npos ? "" : spec.substr(colon + 1);
  if (kind == "none") return std::unique_ptr<device::TrackerDevice>();
  if (kind == "desktop") return std::unique_ptr<device::TrackerDevice>(new DesktopTracker(display));
  if (kind == "simulated") {
    auto keys = io::readTimeline(arg);
    if (!keys) return keys.error();
    return std::unique_ptr<device::TrackerDevice>(new device::SimulatedTracker(std::move(*keys)));
  }
  if (kind == "dtrack" || kind == "opentrack") {
    const auto port = parseNumbers(arg, ',');
    if (!port || port->size() != 1 || port->front() < 1 || port->front() > 65535 || port->front() != std::floor(port->front()))
      return badInput("--tracker " + spec + ": the port must be a number from 1 to 65535");
    device::NetworkTrackerParams p;
    p.protocol = kind == "dtrack" ? device::NetworkProtocol::DTrack2 : device::NetworkProtocol::Opentrack;
    p.port = static_cast<uint16_t>(port->front());
    auto tracker = device::NetworkTracker::open(p);
    if (!tracker) return tracker.error();
    return std::unique_ptr<device::TrackerDevice>(std::move(*tracker));
  }
  return badInput("--tracker: unknown tracker '" + spec + "' (none, desktop, simulated:FILE, dtrack:PORT, opentrack:PORT)");
}

Expected<ViewDirection> parseViewDirection(const std::string& name) {
  const std::string n = toLower(name);
  if (n == "anterior") return ViewDirection::Anterior;
  if (n == "posterior") return ViewDirection::Posterior;
  if (n == "left") return ViewDirection::Left;
  if (n == "right") return ViewDirection::Right;
  if (n == "superior") return ViewDirection::Superior;
  if (n == "inferior") return ViewDirection::Inferior;
  return badInput("--view: unknown direction '" + name + "' (anterior, posterior, left, right, superior, inferior)");
}

Status runViewer(const std::vector<TriangleMesh>& bones, const ViewerOptions& options,
                 const std::function<void(const std::string&)>& info) {
  std::vector<std::string> names;
  for (const TriangleMesh& b : bones) names.push_back(b.name);
  std::optional<size_t> selected;
  if (options.select) {
    for (size_t b = 0; b < names.size() && !selected; ++b)
      if (names[b] == *options.select) selected = b;
    if (!selected) return badInput("--select: no bone named '" + *options.select + "' here");
  }

  auto tracker = openTracker(options.tracker, options.display);
  if (!tracker) return tracker.error();
  auto* desktop = dynamic_cast<DesktopTracker*>(tracker->get());  // owned by the display below
  const bool physical_display = options.stereo != StereoMode::Mono || *tracker;
  osg::ref_ptr<HeadTrackedDisplay> display = new HeadTrackedDisplay(options.display, std::move(*tracker));
  if (options.tracker_time_s) display->pollAt(*options.tracker_time_s);

  auto start = std::chrono::steady_clock::now();
  auto engine = collision::ProximityEngine::create(bones);
  if (!engine) return engine.error();
  size_t triangles = 0;
  for (const TriangleMesh& b : bones) triangles += b.triangleCount();
  info("proximity: bounding-volume hierarchies of " + std::to_string(bones.size()) + " bones (" +
       std::to_string(triangles) + " triangles) built in " + formatNumber(std::round(secondsSince(start) * 1e3)) +
       " ms");
  collision::ProximityWorker worker(std::move(*engine));

  InteractiveScene scene(bones);
  Hud hud(names);
  hud.setHelpVisible(options.show_help);
  osgViewer::Viewer viewer;
  viewer.setThreadingModel(osgViewer::Viewer::SingleThreaded);
  osg::ref_ptr<BoneInteraction> interaction =
      new BoneInteraction(scene, hud, worker, *viewer.getCamera(), options.scene_file);
  std::error_code ec;
  if (options.load_scene && options.screenshot.empty() && !std::filesystem::exists(options.scene_file, ec)) {
    info(options.scene_file.string() + " does not exist yet: the bones start as segmented, Ctrl+S creates it");
  } else if (options.load_scene) {
    if (Status s = interaction->loadScene(); !s) return s;
  }
  interaction->select(selected);

  auto context = openWindow(options);
  if (!context) return context.error();
  osg::Camera* camera = viewer.getCamera();
  camera->setGraphicsContext(context->get());
  camera->setViewport(new osg::Viewport(0, 0, options.width, options.height));
  camera->setProjectionMatrixAsPerspective(kFieldOfViewDegrees, double(options.width) / options.height, 1, 10000);
  camera->setClearColor(osg::Vec4(0.12f, 0.13f, 0.16f, 1));
  const GLenum buffer = context->get()->getTraits()->doubleBuffer ? GL_BACK : GL_FRONT;
  camera->setDrawBuffer(buffer);
  camera->setReadBuffer(buffer);
  hud.resize(options.width, options.height);

  osg::ref_ptr<osg::Group> root = new osg::Group;
  root->addChild(scene.root());
  root->addChild(hud.camera());
  viewer.setSceneData(root);
  osg::ref_ptr<osgGA::TrackballManipulator> manipulator =
      physical_display ? new HeadTrackedManipulator(*display) : new osgGA::TrackballManipulator;
  setHome(*manipulator, scene.bounds(), options.view,
          physical_display ? std::optional<double>(options.display.viewing_distance_mm) : std::nullopt);
  if (physical_display) configureStereo(*camera, options.stereo, *display);
  viewer.setCameraManipulator(manipulator);
  viewer.addEventHandler(interaction);
  osg::ref_ptr<StylusInteraction> stylus;
  if (display->tracked()) {
    stylus = new StylusInteraction(scene, *interaction, *display, hud);
    root->addChild(stylus->cursor());
    viewer.addEventHandler(stylus);
  }
  if (desktop) viewer.addEventHandler(new DesktopTrackerInput(*desktop));
  viewer.addEventHandler(new osgViewer::WindowSizeHandler);
  viewer.realize();
  if (!viewer.isRealized()) return badInput("cannot start OpenGL rendering in the window");

  if (options.screenshot.empty()) {
    info("viewer open: press h for keys and mouse, Esc to quit");
    viewer.run();
    return {};
  }

  if (options.replay_s) {
    constexpr double kStep = 1.0 / 60;
    for (double t = 0; t <= *options.replay_s + kStep / 2; t += kStep) {
      display->pollAt(t);
      viewer.frame();
    }
    viewer.frame();  // the stylus reads the state the last frame polled
  }
  auto report = interaction->waitForProximity();
  osg::ref_ptr<ScreenCapture> capture = new ScreenCapture;
  camera->setFinalDrawCallback(capture);
  for (int f = 0; f < kWarmUpFrames; ++f) viewer.frame();
  capture->arm();
  viewer.frame();
  if (!capture->captured()) return internalError("the rendered frame could not be read back");
  if (Status s = writeImage(*capture->image(), options.screenshot); !s) return s;
  info(Hud::distanceTable(report->report, names) + "wrote " + options.screenshot.string());
  if (!options.write_scene.empty()) {
    std::vector<io::BonePlacement> placements;
    for (size_t b = 0; b < names.size(); ++b) placements.push_back({names[b], interaction->poses()[b]});
    if (Status s = io::writeScene(placements, options.write_scene); !s) return s;
  }
  return {};
}

}  // namespace osteon::viewer
