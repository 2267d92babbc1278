#include "ViewerRun.h"

#include <cmath>

#include <osgGA/TrackballManipulator>
#include <osgViewer/Viewer>
#include <osgViewer/ViewerEventHandlers>

#include "BoneInteraction.h"
#include "PlacementsSaving.h"
#include "TrackerNode.h"
#include "common/Text.h"
#include "device/TrackerFactory.h"
#include "formats/TimelineFile.h"
#include "osgkit/BoneGraphFollower.h"
#include "osgkit/DesktopTrackerInput.h"
#include "osgkit/DisplayWindows.h"
#include "osgkit/Hud.h"
#include "osgkit/InteractiveBoneGraph.h"

namespace osteon::viewer {
namespace {

constexpr double kFieldOfViewDegrees = 30;
constexpr double kHomeMargin = 1.05;  // the home camera stands this much farther than a sphere's fit

}  // namespace

std::pair<osg::Vec3d, osg::Vec3d> viewAxes(ViewDirection view, double turn_deg) {
  osg::Vec3d towards_scene(0, 1, 0), up(0, 0, 1);  // LPS: anterior view looks along +y (posterior), head up
  switch (view) {
    case ViewDirection::Anterior:
      break;
    case ViewDirection::Posterior:
      towards_scene = {0, -1, 0};
      break;
    case ViewDirection::Left:
      towards_scene = {-1, 0, 0};
      break;  // from the patient's left (+x)
    case ViewDirection::Right:
      towards_scene = {1, 0, 0};
      break;
    case ViewDirection::Superior:
      towards_scene = {0, 0, -1};
      up = {0, -1, 0};
      break;
    case ViewDirection::Inferior:
      towards_scene = {0, 0, 1};
      up = {0, -1, 0};
      break;
  }
  towards_scene = osg::Quat(osg::DegreesToRadians(turn_deg), osg::Vec3d(0, 0, 1)) * towards_scene;
  up = osg::Quat(osg::DegreesToRadians(turn_deg), osg::Vec3d(0, 0, 1)) * up;
  return {towards_scene, up};
}

osg::BoundingSphere framingSphere(const osg::BoundingBox& box, ViewDirection view, double turn_deg, double aspect) {
  const auto [towards, up] = viewAxes(view, turn_deg);
  const osg::Vec3d right = towards ^ up;
  double half_up = 0, half_right = 0;
  for (unsigned c = 0; c < 8; ++c) {
    const osg::Vec3d corner = osg::Vec3d(box.corner(c)) - osg::Vec3d(box.center());
    half_up = std::max(half_up, std::abs(corner * up));
    half_right = std::max(half_right, std::abs(corner * right));
  }
  return {box.center(), static_cast<float>(std::max(half_up, half_right / std::max(aspect, 1e-3)))};
}

osg::BoundingSphere fillingSphere(const osg::BoundingBox& box, ViewDirection view, double turn_deg, double aspect,
                                  double fill) {
  const auto [towards, up] = viewAxes(view, turn_deg);
  const osg::Vec3d right = towards ^ up;
  const double tan_up = std::tan(osg::DegreesToRadians(kFieldOfViewDegrees / 2)), tan_right = tan_up * aspect;
  // The camera's distance from the box's centre at which no corner lies outside
  // `fill` of the window: a near corner looks larger than a far one.
  double distance = 0;
  for (unsigned c = 0; c < 8; ++c) {
    const osg::Vec3d corner = osg::Vec3d(box.corner(c)) - osg::Vec3d(box.center());
    const double nearer = corner * towards;  // < 0: towards the camera
    distance = std::max({distance, std::abs(corner * up) / (fill * tan_up) - nearer,
                         std::abs(corner * right) / (fill * tan_right) - nearer});
  }
  // The sphere setHome puts at that distance.
  return {box.center(),
          static_cast<float>(distance * std::sin(osg::DegreesToRadians(kFieldOfViewDegrees / 2)) / kHomeMargin)};
}

void setHome(osgGA::TrackballManipulator& manipulator, const osg::BoundingSphere& bounds, ViewDirection view,
             std::optional<double> distance_mm, double turn_deg) {
  const auto [towards_scene, up] = viewAxes(view, turn_deg);
  const double distance =
      distance_mm ? *distance_mm
                  : bounds.radius() / std::sin(osg::DegreesToRadians(kFieldOfViewDegrees / 2)) * kHomeMargin;
  manipulator.setHomePosition(bounds.center() - towards_scene * distance, bounds.center(), up);
}

Expected<ViewerWindows> openViewerWindows(osgViewer::Viewer& viewer, osgkit::HeadTrackedDisplay& display,
                                          osgkit::InteractiveBoneGraph& graph, osgkit::Hud& hud, bool life_size,
                                          bool headless, const std::function<void(const std::string&)>& info) {
  auto windows = osgkit::openDisplayWindows(viewer, display, {life_size, headless});
  if (!windows) return windows.error();
  osg::Camera* camera = viewer.getCamera();
  const osg::Viewport* first_screen = camera->getViewport();
  camera->setProjectionMatrixAsPerspective(kFieldOfViewDegrees, first_screen->width() / first_screen->height(), 1,
                                           10000);
  ViewerWindows opened{std::move(*windows), new osg::Group};
  if (const std::string notes = osgkit::placeOverlay(viewer, display.config(), opened.windows, hud, *opened.root);
      !notes.empty())
    info(notes);
  if (!hud.helpFits()) hud.setHelpVisible(false);  // it would cover a narrow screen: h shows it
  opened.root->addChild(graph.root());
  opened.root->addChild(hud.camera());
  opened.root->getOrCreateStateSet()->setMode(GL_RESCALE_NORMAL, osg::StateAttribute::ON);  // magnified scenes
  viewer.setSceneData(opened.root);
  return opened;
}

osg::ref_ptr<osgGA::TrackballManipulator> RunDisplay::makeManipulator() const {
  if (life_size) return new osgkit::HeadTrackedManipulator(*display);
  return new osgGA::TrackballManipulator;
}

std::optional<double> RunDisplay::homeDistance() const {
  return life_size ? std::optional<double>(display->config().sceneDistance()) : std::nullopt;
}

Expected<RunDisplay> openRunDisplay(const ViewerOptions& options) {
  auto tracker = device::openTracker(options.display, formats::readTimeline);
  if (!tracker) return tracker.error();
  RunDisplay shown;
  shown.desktop = dynamic_cast<device::DesktopTracker*>(tracker->get());
  shown.life_size = options.life_size || *tracker || options.display.stereo != device::StereoMode::Mono;
  shown.display = new osgkit::HeadTrackedDisplay(options.display, std::move(*tracker));
  if (options.tracker_time_s) shown.display->pollAt(*options.tracker_time_s);
  return shown;
}

Status realizeViewer(osgViewer::Viewer& viewer, const RunDisplay& shown, osgkit::InteractiveBoneGraph& graph,
                     editing::BoneEditor& editor, osgkit::Hud& hud, BoneInteraction& interaction, osg::Group& root) {
  viewer.addEventHandler(&interaction);
  if (shown.display->tracked()) root.addChild(new TrackerNode(*shown.display, graph, editor, hud, interaction));
  if (shown.desktop) viewer.addEventHandler(new osgkit::DesktopTrackerInput(*shown.desktop, viewer.getCamera()));
  viewer.addEventHandler(new osgViewer::WindowSizeHandler);
  viewer.realize();
  if (!viewer.isRealized()) return badInput("cannot start OpenGL rendering in the window");
  return {};
}

std::filesystem::path autosavePlacementsFile(const std::filesystem::path& placements_file) {
  std::string name = placements_file.filename().string();
  const std::string suffix = ".scene.json";
  if (endsWith(name, suffix)) name.resize(name.size() - suffix.size());
  return placements_file.parent_path() / (name + ".autosave.scene.json");
}

std::filesystem::path defaultPlacementsFile(const std::filesystem::path& input) {
  std::filesystem::path path = input.lexically_normal();
  if (path.filename().empty()) path = path.parent_path();  // "meshes/" names the folder meshes
  std::error_code ec;
  const std::string name = path.filename().string();
  if (std::filesystem::is_directory(path, ec)) return path.parent_path() / (name + ".scene.json");
  return path.parent_path() / (name.substr(0, name.find('.')) + ".scene.json");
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

std::string helpTextFor(const ViewerOptions& options) {
  std::string text = viewerHelpText();
  const std::string quit = "Esc  quit";
  if (const size_t at = text.find(quit); at != std::string::npos)
    text.replace(at, quit.size(), "Esc  " + options.esc_does);
  return text;
}

namespace {

// Once the worker has built the hierarchies (or failed to): one line saying so; true then.
bool sayWhenBuilt(const collision::ProximityWorker& worker, const std::vector<TriangleMesh>& bones,
                  const std::function<void(const std::string&)>& info) {
  if (const auto failed = worker.failure()) {
    info("proximity off: " + failed->message);
    return true;
  }
  const std::optional<double> seconds = worker.builtSeconds();
  if (!seconds) return false;
  size_t triangles = 0;
  for (const TriangleMesh& b : bones) triangles += b.triangleCount();
  info("proximity: bounding-volume hierarchies of " + std::to_string(bones.size()) + " bones (" +
       std::to_string(triangles) + " triangles) built in " + formatNumber(std::round(*seconds * 1e3)) +
       " ms, the window open meanwhile");
  return true;
}

}  // namespace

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

  auto shown = openRunDisplay(options);
  if (!shown) return shown.error();

  // The hierarchies are built on the worker while the window opens (about a
  // second for 31 bones); bad meshes are refused before.
  if (Status s = collision::ProximityEngine::checkMeshes(bones); !s) return s;
  collision::ProximityWorker worker([&bones] { return collision::ProximityEngine::create(bones); });

  osgkit::InteractiveBoneGraph graph(bones);
  editing::BoneEditor editor(osgkit::editedBones(graph));
  osgkit::BoneGraphFollower follower(editor, graph);
  osgkit::Hud hud(names, helpTextFor(options));
  hud.setHelpVisible(options.show_help);
  if (options.table_rows) hud.setTableRows(*options.table_rows);
  osgViewer::Viewer viewer;
  viewer.setThreadingModel(osgViewer::Viewer::SingleThreaded);
  osg::ref_ptr<BoneInteraction> interaction =
      new BoneInteraction(editor, graph, hud, worker, *viewer.getCamera(), options.placements_file);
  std::error_code ec;
  if (options.load_placements && !std::filesystem::exists(options.placements_file, ec)) {
    info(options.placements_file.string() + " does not exist yet: the bones start as segmented, Ctrl+S creates it");
  } else if (options.load_placements) {
    if (Status s = interaction->loadPlacements(); !s) return s;
  }
  editor.select(selected);
  if (!options.notice.empty()) interaction->say(options.notice);

  auto windows = openViewerWindows(viewer, *shown->display, graph, hud, shown->life_size, false, info);
  if (!windows) return windows.error();
  osg::ref_ptr<osgGA::TrackballManipulator> manipulator = shown->makeManipulator();
  setHome(*manipulator, graph.bounds(), options.view, shown->homeDistance());
  viewer.setCameraManipulator(manipulator);
  if (Status s = realizeViewer(viewer, *shown, graph, editor, hud, *interaction, *windows->root); !s) return s;

  viewer.setKeyEventSetsDone(0);  // Esc goes to the interaction: it asks first about unsaved moves
  interaction->onQuit([&viewer] { viewer.setDone(true); });
  info("viewer open: press h for keys and mouse, Esc: " + options.esc_does);
  bool said_built = false;
  while (!viewer.done()) {
    viewer.frame();
    if (!said_built) said_built = sayWhenBuilt(worker, bones, info);
    if (options.after_frame && !options.after_frame(editor)) break;
  }
  // Closed some other way (the window's close button) with moves not saved: keep them.
  if (editor.hasUnsavedMoves() && !interaction->quitWithoutSaving()) {
    const std::filesystem::path kept = autosavePlacementsFile(options.placements_file);
    if (Status s = viewer::savePlacements(editor, kept); !s) return s;
    info("unsaved moves kept in " + kept.string() + " (open them with --scene " + kept.string() + ")");
  }
  return {};
}

}  // namespace osteon::viewer
