#include "SceneWindow.h"

#include <algorithm>
#include <chrono>

#include <osgGA/TrackballManipulator>
#include <osgViewer/Viewer>

#include "BoneInteraction.h"
#include "PlacementsSaving.h"
#include "osgkit/BoneGraphFollower.h"
#include "osgkit/DisplayWindows.h"
#include "osgkit/Hud.h"
#include "osgkit/InteractiveBoneGraph.h"

namespace osteon::scene_app {
namespace {

constexpr int kWarmUpFrames = 2;  // fonts and buffers are built on the first frames

// The trackball centre's place and the magnification that make the bones' bounds
// fill `fill` of the first screen's smaller side, just in front of it: a knee as
// tall as a CAVE's front wall, or filling a monitor, a quarter of it out of the screen.
void magnify(osgkit::HeadTrackedDisplay& display, const osg::BoundingSphere& bounds, double fill,
             const std::optional<Vec3>& centre_mm) {
  const device::DisplayConfig& c = display.config();
  const device::ScreenRect& s = c.screens.front().corners;
  const Vec3 right = s.lower_right - s.lower_left, up = s.upper_left - s.lower_left;
  const Vec3 centre = s.lower_left + 0.5 * right + 0.5 * up;
  const double radius = fill * std::min(norm(right), norm(up)) / 2;
  const Vec3 towards_head = normalized(c.head_mm - centre);
  const Vec3 place = centre_mm ? *centre_mm : centre + (radius / 4) * towards_head;
  display.setMagnification(radius / std::max(1e-3, static_cast<double>(bounds.radius())),
                           osg::Vec3d(place[0], place[1], place[2]));
}

// Enter: on (ends a wait, re-judges a held check, finishes an animation); Backspace:
// back to the last wait. Before the viewer's handler, which has the other keys.
class SceneKeys : public osgGA::GUIEventHandler {
 public:
  explicit SceneKeys(scene::SceneRun& run) : run_(run) {}
  bool handle(const osgGA::GUIEventAdapter& event, osgGA::GUIActionAdapter&) override {
    if (event.getEventType() != osgGA::GUIEventAdapter::KEYDOWN) return false;
    switch (event.getKey()) {
      case osgGA::GUIEventAdapter::KEY_Return:
      case osgGA::GUIEventAdapter::KEY_KP_Enter:
        run_.press(formats::WaitFor::Key);
        run_.update(0);  // what takes no time is done before the next key (a Ctrl+S) is handled
        return true;
      case osgGA::GUIEventAdapter::KEY_BackSpace:
        run_.back();
        run_.update(0);
        return true;
      default:
        return false;
    }
  }

 private:
  scene::SceneRun& run_;
};

// Shows the run's look on the graph and the overlay, and the script's views.
class ScenePresenter {
 public:
  // `step_list`: the overlay's help shows the run's steps (else it keeps its text).
  ScenePresenter(const scene::SceneRun& run, const editing::BoneEditor& editor, osgkit::InteractiveBoneGraph& graph,
                 osgkit::Hud& hud, osgGA::TrackballManipulator& manipulator, const osg::BoundingSphere& home_bounds,
                 std::optional<double> distance_mm, bool step_list, double aspect, std::optional<double> desktop_fill)
      : run_(run),
        editor_(editor),
        graph_(graph),
        hud_(hud),
        manipulator_(manipulator),
        bounds_(home_bounds),
        distance_mm_(distance_mm),
        step_list_(step_list),
        aspect_(aspect),
        desktop_fill_(desktop_fill) {}

  // Only when the run changed since the last call (its look, step or a verdict):
  // the viewer's interaction already shows each new report and selection.
  void show(const viewer::BoneInteraction& interaction) {
    if (shown_revision_ == run_.revision()) return;
    shown_revision_ = run_.revision();
    const scene::SceneLook& look = run_.look();
    for (size_t b = 0; b < graph_.boneCount(); ++b) {
      graph_.setVisible(b, look.visible[b]);
      graph_.setHighlighted(b, look.highlighted[b]);
    }
    graph_.setNamesVisible(look.named);
    graph_.setRulerVisible(look.ruler);
    graph_.setShownPair(look.distance);  // drawn from the report shown now, and every one after
    if (const auto report = interaction.shownReport()) graph_.showProximity(report->report, editor_.selected());
    hud_.showCaption(look.caption);
    if (step_list_) hud_.setHelpText(stepList(run_));
    if (look.view != shown_view_) {
      shown_view_ = look.view;
      formats::SceneView view;
      if (auto it = run_.script().views.find(look.view); it != run_.script().views.end()) view = it->second;
      // A view that frames bones frames them as placed now; the others, every bone as segmented.
      const viewer::ViewDirection from = *viewer::parseViewDirection(view.from);
      osg::BoundingSphere bounds = bounds_;
      if (!view.frame.empty()) {
        std::vector<size_t> framed;
        for (const std::string& name : view.frame) framed.push_back(*editor_.boneNamed(name));
        bounds = viewer::framingSphere(graph_.boxOf(framed), from, view.turn_deg, aspect_);
      } else if (desktop_fill_) {  // `scale: fill` on a desktop: every bone as placed fills that share of the window
        std::vector<size_t> every(graph_.boneCount());
        for (size_t b = 0; b < every.size(); ++b) every[b] = b;
        bounds = viewer::fillingSphere(graph_.boxOf(every), from, view.turn_deg, aspect_, *desktop_fill_);
      }
      bounds.radius() /= view.zoom;
      const std::optional<double> distance =
          distance_mm_ ? std::optional<double>(*distance_mm_ / view.zoom) : std::nullopt;
      viewer::setHome(manipulator_, bounds, from, distance, view.turn_deg);
      manipulator_.home(0);
    }
  }

 private:
  const scene::SceneRun& run_;
  const editing::BoneEditor& editor_;
  osgkit::InteractiveBoneGraph& graph_;
  osgkit::Hud& hud_;
  osgGA::TrackballManipulator& manipulator_;
  osg::BoundingSphere bounds_;
  std::optional<double> distance_mm_;
  bool step_list_;
  double aspect_;                       // the first window's width over its height: framing fills it
  std::optional<double> desktop_fill_;  // `scale: fill` where the display is no life-size one
  std::optional<std::string> shown_view_;
  std::optional<uint64_t> shown_revision_;
};

}  // namespace

std::string stepList(const scene::SceneRun& run) {
  const formats::SceneScript& script = run.script();
  std::string text = (script.title.empty() ? script.file.filename().string() : script.title) + "\n";
  // The steps around the current one: a long lesson's list must not cover the bones.
  constexpr size_t kBefore = 3, kAfter = 6;
  const size_t first = run.current() > kBefore ? run.current() - kBefore : 0;
  const size_t last = std::min(script.steps.size(), first + kBefore + kAfter + 1);
  if (first > 0) text += "  …\n";
  for (size_t s = first; s < last; ++s) {
    const formats::SceneStep& step = script.steps[s];
    std::string mark = s == run.current() ? "> " : "  ";
    std::string verdict;
    if (auto it = run.outcomes().find(step.number); it != run.outcomes().end())
      verdict = it->second.passed ? "   ok" : "   NOT YET: " + it->second.message.substr(step.where().size() + 2);
    text += mark + std::to_string(step.number) + ". " + scene::stepSummary(step) + verdict + "\n";
  }
  if (last < script.steps.size()) text += "  … " + std::to_string(script.steps.size() - last) + " more\n";
  text += run.finished() ? "(done: Backspace goes back, Esc quits)"
                         : "Enter: on     Backspace: back     h: hide this     Esc: quit";
  return text;
}

namespace {

using DriverStep = std::function<Status(const formats::SceneStep&)>;

// The display's tracker (a simulated timeline) played from 0 to `seconds` at 60 Hz, a frame each.
Status replayTracker(osgkit::HeadTrackedDisplay& display, osgViewer::Viewer& viewer, double seconds) {
  constexpr double kStep = 1.0 / 60;
  for (double t = 0; t <= seconds + kStep / 2; t += kStep) {
    display.pollAt(t);
    viewer.frame();
  }
  return {};
}

// As fast as it goes: no waits, each screenshot, replay and save as its step comes.
Status runHeadless(scene::SceneRun& run, const DriverStep& driverStep) {
  while (!run.finished()) {
    run.update(0);
    if (const formats::SceneStep* step = run.pendingDriverStep()) {
      if (Status s = driverStep(*step); !s) return s;
      run.driverStepDone();
    }
  }
  return {};
}

// Frame after frame until the window closes: the run's clock, its driver's steps, the
// stylus's small button ending a wait.
Status runInWindow(scene::SceneRun& run, osgViewer::Viewer& viewer, osgkit::HeadTrackedDisplay& display,
                   const std::function<void()>& present, const DriverStep& driverStep) {
  auto last = std::chrono::steady_clock::now();
  bool small_button = false;
  while (!viewer.done()) {
    const auto now = std::chrono::steady_clock::now();
    run.update(std::chrono::duration<double>(now - last).count());
    last = now;
    if (const formats::SceneStep* step = run.pendingDriverStep()) {
      if (Status s = driverStep(*step); !s) return s;
      run.driverStepDone();
    }
    const bool pressed = display.deviceState().small_button;
    if (pressed && !small_button) run.press(formats::WaitFor::Button);
    small_button = pressed;
    present();
    viewer.frame();
  }
  return {};
}

}  // namespace

Expected<SceneResult> runScene(SceneBones bones, const formats::SceneScript& script, const SceneRunOptions& options,
                               const std::function<void(const std::string&)>& info) {
  auto shown = viewer::openRunDisplay(options.display);
  if (!shown) return shown.error();
  osgkit::HeadTrackedDisplay& display = *shown->display;

  auto engine = collision::ProximityEngine::create(bones.meshes);
  if (!engine) return engine.error();
  collision::ProximityWorker worker(std::move(*engine));

  osgkit::InteractiveBoneGraph graph(bones.meshes);
  const osg::BoundingSphere home_bounds = graph.bounds();  // as segmented: views do not jump as bones move
  editing::BoneEditor editor(osgkit::editedBones(graph));
  osgkit::BoneGraphFollower follower(editor, graph);
  osgkit::Hud hud(bones.names(), options.help_text.value_or(""));
  hud.setTableVisible(options.show_table.value_or(script.table && !options.headless));
  hud.setHelpVisible(options.show_help.value_or(script.step_list));
  if (options.display.table_rows) hud.setTableRows(*options.display.table_rows);

  osgViewer::Viewer viewer;
  viewer.setThreadingModel(osgViewer::Viewer::SingleThreaded);
  const std::filesystem::path placements_file = options.output / (script.file.stem().stem().string() + ".scene.json");
  osg::ref_ptr<viewer::BoneInteraction> interaction =
      new viewer::BoneInteraction(editor, graph, hud, worker, *viewer.getCamera(), placements_file);
  // The checks judge the report the window shows: the viewer's own proximity thread.
  scene::SceneRun run(
      script, std::move(bones.placements), editor, [&interaction] { return interaction->waitForProximity()->report; },
      options.headless);
  if (options.placements)
    if (Status s = viewer::loadPlacements(editor, *options.placements); !s) return s.error();
  auto opened = viewer::openViewerWindows(viewer, display, graph, hud, shown->life_size, options.headless, info);
  if (!opened) return opened.error();
  std::vector<osgkit::DisplayWindow>& windows = opened->windows;
  osg::ref_ptr<osgGA::TrackballManipulator> manipulator = shown->makeManipulator();
  const std::optional<double> distance = shown->homeDistance();
  if (script.fill && shown->life_size) magnify(display, home_bounds, *script.fill, script.fill_centre_mm);
  viewer::setHome(*manipulator, home_bounds, viewer::ViewDirection::Anterior, distance);
  viewer.setCameraManipulator(manipulator);
  viewer.addEventHandler(new SceneKeys(run));  // before the interaction, which has the other keys
  if (Status s = viewer::realizeViewer(viewer, *shown, graph, editor, hud, *interaction, *opened->root); !s)
    return s.error();

  const device::WindowConfig& first = display.config().windows.front();
  ScenePresenter presenter(run, editor, graph, hud, *manipulator, home_bounds, distance, !options.help_text,
                           static_cast<double>(first.width) / std::max(1, first.height),
                           shown->life_size ? std::nullopt : script.fill);
  SceneResult result;
  // The steps only this loop can do: a screenshot, a tracker replay, saving placements.
  const DriverStep driverStep = [&](const formats::SceneStep& step) -> Status {
    if (step.kind == formats::SceneStepKind::Replay) return replayTracker(display, viewer, step.seconds);
    if (step.kind == formats::SceneStepKind::SavePlacements) {
      const std::filesystem::path path = options.output / step.file;
      if (Status s = viewer::savePlacements(editor, path); !s) return s;
      info("saved the placements in " + path.string());
      return {};
    }
    presenter.show(*interaction);
    auto report = interaction->waitForProximity();
    for (int f = 0; f < kWarmUpFrames; ++f) viewer.frame();
    for (osgkit::DisplayWindow& w : windows) w.capture->arm();
    viewer.frame();
    auto wrote = osgkit::writeWindowScreenshots(windows, options.output / step.file);
    if (!wrote) return wrote.error();
    result.screenshots.push_back(*wrote);
    info((options.print_distances ? osgkit::Hud::distanceTable(report->report, bones.names()) : "") + "wrote " +
         *wrote);
    return {};
  };

  if (options.headless) {
    if (Status s = runHeadless(run, driverStep); !s) return s.error();
  } else {
    viewer.setKeyEventSetsDone(0);
    interaction->onQuit([&viewer] { viewer.setDone(true); });
    info("scene open: Enter steps on, Backspace back, h hides the step list, Esc quits");
    if (Status s = runInWindow(
            run, viewer, display, [&] { presenter.show(*interaction); }, driverStep);
        !s)
      return s.error();
  }
  for (const auto& [number, outcome] : run.outcomes()) result.outcomes.push_back(outcome);
  return result;
}

}  // namespace osteon::scene_app
