#include "BoneInteraction.h"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <map>

#include "PlacementsSaving.h"
#include "osgkit/BonePicking.h"
#include "osgkit/MousePointer.h"

namespace osteon::viewer {
namespace {

using osgGA::GUIEventAdapter;

constexpr double kClickTolerance = 0.01;       // NDC: a press and release closer than this is a click
constexpr double kRotateDegreesPerUnit = 180;  // a drag across half the window turns 180°
constexpr double kDepthMmPerUnit = 100;
constexpr double kWheelStepMm = 2;

bool ctrlHeld(const GUIEventAdapter& e) { return e.getModKeyMask() & GUIEventAdapter::MODKEY_CTRL; }
bool shiftHeld(const GUIEventAdapter& e) { return e.getModKeyMask() & GUIEventAdapter::MODKEY_SHIFT; }

}  // namespace

BoneInteraction::BoneInteraction(editing::BoneEditor& editor, osgkit::InteractiveBoneGraph& graph, osgkit::Hud& hud,
                                 collision::ProximityWorker& worker, osg::Camera& camera,
                                 std::filesystem::path placements_file)
    : editor_(editor),
      graph_(graph),
      hud_(hud),
      worker_(worker),
      camera_(&camera),
      placements_file_(std::move(placements_file)) {
  editor_.addObserver(*this);
  refreshStatus();
}

BoneInteraction::~BoneInteraction() { editor_.removeObserver(*this); }

CameraFrame BoneInteraction::cameraFrame() const {
  const osg::Camera& camera = drag_camera_ ? *drag_camera_ : *camera_;
  return {camera.getViewMatrix(), camera.getProjectionMatrix()};
}

void BoneInteraction::posesChanged(const std::vector<size_t>& /*bones*/) {
  if (!editor_.measurements().empty()) measurementsChanged();
  refreshStatus();
}

void BoneInteraction::measurementsChanged() {
  std::vector<std::pair<Vec3, Vec3>> segments;
  for (const editing::Measurement& m : editor_.measurements())
    segments.emplace_back(editor_.worldPoint(m.from_bone, m.from_mm), editor_.worldPoint(m.to_bone, m.to_mm));
  graph_.showMeasurements(segments);
}

void BoneInteraction::measureAt(const osgkit::Pick& pick) {
  const Pose& pose = editor_.pose(pick.bone);
  const Vec3 segmented = transposed(pose.rotation) * (pick.point_world - pose.translation_mm);
  if (!measure_from_) {
    measure_from_ = std::make_pair(pick.bone, segmented);
    say("measuring from " + editor_.name(pick.bone) + ": click (or press the stylus on) the second point");
    return;
  }
  const editing::Measurement m{measure_from_->first, pick.bone, measure_from_->second, segmented};
  measure_from_.reset();
  editor_.addMeasurement(m);
  char distance[32];
  std::snprintf(distance, sizeof distance, "%.2f mm", editor_.distance(m));
  say(editor_.name(m.from_bone) + " to " + editor_.name(m.to_bone) + ": " + distance +
      " (Ctrl+S saves it with the scene; m again to stop measuring)");
}

bool BoneInteraction::takeStylusPress(const osgkit::Pick& pick) {
  if (!measuring_) return false;
  measureAt(pick);
  return true;
}

void BoneInteraction::selectionChanged(std::optional<size_t> bone) {
  if (shown_) graph_.showProximity(shown_->report, bone);
  refreshStatus();
}

void BoneInteraction::historyChanged() { refreshStatus(); }

Status BoneInteraction::savePlacements() {
  Status status = viewer::savePlacements(editor_, placements_file_);
  say(status ? "saved " + placements_file_.string() : status.error().message);
  return status;
}

Status BoneInteraction::loadPlacements() {
  Status status = viewer::loadPlacements(editor_, placements_file_);
  say(status ? "loaded " + placements_file_.string() : status.error().message);
  return status;
}

void BoneInteraction::update() {
  if (submitted_version_ != editor_.posesVersion()) {
    submitted_generation_ = worker_.submit(editor_.poses());
    submitted_version_ = editor_.posesVersion();
  }
  auto latest = worker_.latest();
  if (latest && latest != shown_) {
    shown_ = latest;
    graph_.showProximity(latest->report, editor_.selected());
    hud_.showDistances(*latest);
  }
}

std::shared_ptr<const collision::TimedReport> BoneInteraction::waitForProximity() {
  update();
  worker_.waitFor(submitted_generation_);
  update();
  return shown_;
}

void BoneInteraction::say(const std::string& message) {
  message_ = message;
  refreshStatus();
}

void BoneInteraction::refreshStatus() {
  std::string status;
  if (const auto selected = editor_.selected()) {
    const size_t b = *selected;
    const double moved = norm(editor_.centre(b) - editor_.localCentre(b));
    char line[200];
    std::snprintf(line, sizeof line, "selected: %s (moved %.1f mm, turned %.1f deg)", editor_.name(b).c_str(), moved,
                  rotationAngle(editor_.pose(b).rotation) * 180 / M_PI);
    status = line;
  } else {
    status = "no bone selected: click one";
  }
  std::string locked;
  for (size_t b = 0; b < editor_.boneCount(); ++b)
    if (editor_.locked(b)) locked += (locked.empty() ? "" : ", ") + editor_.name(b);
  if (!locked.empty()) status += "   locked: " + locked;
  status += "   undo " + std::to_string(editor_.history().undoCount()) + ", redo " +
            std::to_string(editor_.history().redoCount());
  if (!message_.empty()) status += "   " + message_;
  hud_.showStatus(status);
}

void BoneInteraction::undo() {
  if (!editor_.undo()) say("nothing to undo");
}

void BoneInteraction::redo() {
  if (!editor_.redo()) say("nothing to redo");
}

bool BoneInteraction::startDrag(Drag mode, const GUIEventAdapter& event) {
  message_.clear();
  const osgkit::MousePointer pointer = osgkit::mousePointer(event, camera_.get());
  const auto pick = osgkit::pickBone(*pointer.camera, graph_, pointer.x, pointer.y);
  if (pick && editor_.locked(pick->bone)) {
    say(editor_.name(pick->bone) + " is locked (L unlocks every bone)");
    return false;
  }
  if (pick) {
    if (editor_.selected() != pick->bone) editor_.select(pick->bone);
    drag_anchor_ = pick->point_world;
  } else if (editor_.selected()) {
    drag_anchor_ = editor_.centre(*editor_.selected());
  } else {
    return false;  // nothing to move: the camera may have the event
  }
  drag_ = mode;
  drag_camera_ = pointer.camera;
  drag_start_pose_ = editor_.pose(*editor_.selected());
  editor_.beginMove(*editor_.selected());
  press_x_ = pointer.x;
  press_y_ = pointer.y;
  return true;
}

// The viewer's mouse and keys, one row per help line: the help panel is written
// from these rows and the key handler dispatches through them, so a binding is
// declared once. A row without chords is handled elsewhere: the mouse (handle()),
// the desktop stylus's keys (osgkit/DesktopTrackerInput), Space (OSG's camera
// manipulator).
struct BoneInteraction::KeyRow {
  const char* section;  // "Mouse" or "Keys"
  const char* keys;     // the help's first column
  const char* does;     // its second
  std::vector<KeyChord> chords;
};

const std::vector<BoneInteraction::KeyRow>& BoneInteraction::keyRows() {
  using B = BoneInteraction;
  using K = GUIEventAdapter;
  static const std::vector<KeyRow> rows = {
      {"Mouse", "left click", "select the bone under the cursor (background: none)", {}},
      {"Mouse", "left drag", "turn the camera      middle: pan      right / wheel: zoom", {}},
      {"Mouse", "Ctrl + left drag", "move the selected bone in the screen plane", {}},
      {"Mouse", "Shift + left drag", "rotate the selected bone about its centre", {}},
      {"Mouse", "Ctrl + right drag", "move the selected bone towards / away from you", {}},
      {"Keys", "Tab", "select the next bone", {{K::KEY_Tab, false, &B::selectNextKey}}},
      {"Keys",
       "arrows, PgUp/PgDn",
       "nudge the selected bone 1 mm (Shift: 0.1 mm)",
       {{K::KEY_Left, false, &B::nudgeKey},
        {K::KEY_Right, false, &B::nudgeKey},
        {K::KEY_Up, false, &B::nudgeKey},
        {K::KEY_Down, false, &B::nudgeKey},
        {K::KEY_Page_Up, false, &B::nudgeKey},
        {K::KEY_Page_Down, false, &B::nudgeKey}}},
      {"Keys",
       "[ ]",
       "rotate it 1 degree about the view axis (Shift: 0.1)",
       {{'[', false, &B::nudgeKey},
        {'{', false, &B::nudgeKey},
        {']', false, &B::nudgeKey},
        {'}', false, &B::nudgeKey}}},
      {"Keys", "Ctrl+Z / Ctrl+Y", "undo / redo", {{'z', true, &B::undoKey}, {'y', true, &B::redoKey}}},
      {"Keys",
       "r / R",
       "reset the selected bone / all bones",
       {{'r', false, &B::resetSelectedKey}, {'R', false, &B::resetAllKey}}},
      {"Keys",
       "l / L",
       "lock the selected bone (no picking, no moving) / unlock all",
       {{'l', false, &B::lockKey}, {'L', false, &B::unlockAllKey}}},
      {"Keys",
       "m / M",
       "measure: click two points on the bones / clear the measurements",
       {{'m', false, &B::measureKey}, {'M', false, &B::clearMeasurementsKey}}},
      {"Keys", "u", "a 100 mm ruler under the bones (true size)", {{'u', false, &B::rulerKey}}},
      {"Keys",
       "Ctrl+S / Ctrl+L",
       "save / load the scene file (bone transforms)",
       {{'s', true, &B::saveKey}, {'l', true, &B::loadKey}}},
      {"Keys", "G (hold) / N", "the stylus (--tracker desktop: the mouse): grab / next bone", {}},
      {"Keys",
       "Space",
       "home camera     h  this help     Esc  quit",
       {{'h', false, &B::helpKey}, {K::KEY_Escape, false, &B::quitKey}}},
  };
  return rows;
}

const std::string& viewerHelpText() { return BoneInteraction::helpText(); }

const std::string& BoneInteraction::helpText() {
  static const std::string text = [] {
    std::string out, section;
    for (const KeyRow& row : keyRows()) {
      if (row.section != section) out += (section = row.section) + "\n";
      std::string keys = row.keys;
      keys.resize(std::max<size_t>(keys.size() + 1, 20), ' ');
      out += "  " + keys + row.does + "\n";
    }
    out.pop_back();  // no newline after the last line
    return out;
  }();
  return text;
}

bool BoneInteraction::handleKey(const GUIEventAdapter& event) {
  message_.clear();  // what the last action said is stale once the user does something else
  quit_was_asked_ = quit_asked_;
  quit_asked_ = false;
  // With Ctrl, X gives the key as a control character: its unmodified key names it.
  const bool ctrl = ctrlHeld(event) && event.getKey() != GUIEventAdapter::KEY_Escape;
  const int key =
      ctrl ? std::tolower(event.getUnmodifiedKey() ? event.getUnmodifiedKey() : event.getKey()) : event.getKey();
  for (const KeyRow& row : keyRows())
    for (const KeyChord& chord : row.chords)
      if (chord.ctrl == ctrl && chord.key == key) return (this->*chord.run)(event);
  return false;
}

bool BoneInteraction::quitKey(const GUIEventAdapter&) {
  if (editor_.hasUnsavedMoves() && !quit_was_asked_) {
    quit_asked_ = true;
    say("unsaved moves: Ctrl+S saves them to " + placements_file_.string() + "; Esc again quits without saving");
    return true;
  }
  quit_without_saving_ = editor_.hasUnsavedMoves();
  if (quit_) quit_();
  return true;
}

bool BoneInteraction::undoKey(const GUIEventAdapter& event) {
  shiftHeld(event) ? redo() : undo();
  return true;
}

bool BoneInteraction::redoKey(const GUIEventAdapter&) {
  redo();
  return true;
}

bool BoneInteraction::saveKey(const GUIEventAdapter&) {
  (void)savePlacements();
  return true;
}

bool BoneInteraction::loadKey(const GUIEventAdapter&) {
  (void)loadPlacements();
  return true;
}

bool BoneInteraction::selectNextKey(const GUIEventAdapter&) {
  editor_.selectNext();
  return true;
}

bool BoneInteraction::helpKey(const GUIEventAdapter&) {
  hud_.setHelpVisible(!hud_.helpVisible());
  return true;
}

bool BoneInteraction::resetSelectedKey(const GUIEventAdapter&) {
  if (editor_.selected())
    editor_.resetSelected();
  else
    say("no bone selected: click one (R resets every bone)");
  return true;
}

bool BoneInteraction::resetAllKey(const GUIEventAdapter&) {
  editor_.resetAll();
  return true;
}

bool BoneInteraction::lockKey(const GUIEventAdapter&) {
  if (const auto selected = editor_.selected()) {
    editor_.setLocked(*selected, true);
    say(editor_.name(*selected) + " locked: it cannot be picked or moved (L unlocks every bone)");
  } else {
    say("no bone selected: click the one to lock");
  }
  return true;
}

bool BoneInteraction::unlockAllKey(const GUIEventAdapter&) {
  for (size_t b = 0; b < editor_.boneCount(); ++b) editor_.setLocked(b, false);
  say("every bone unlocked");
  return true;
}

bool BoneInteraction::measureKey(const GUIEventAdapter&) {
  measuring_ = !measuring_;
  measure_from_.reset();
  say(measuring_ ? "measuring: click two points on the bones, or press the stylus on them" : "measuring off");
  return true;
}

bool BoneInteraction::clearMeasurementsKey(const GUIEventAdapter&) {
  editor_.clearMeasurements();
  say("measurements cleared");
  return true;
}

bool BoneInteraction::rulerKey(const GUIEventAdapter&) {
  graph_.setRulerVisible(!graph_.rulerVisible());
  return true;
}

// Arrows and PgUp/PgDn move the selected bone along the view's axes, [ and ] turn
// it about the view axis; nothing selected: the key is not the viewer's.
bool BoneInteraction::nudgeKey(const GUIEventAdapter& event) {
  const auto selected = editor_.selected();
  if (!selected) return false;
  const CameraAxes axes = cameraAxes(cameraFrame());
  const double step = shiftHeld(event) ? 0.1 : 1.0;
  Pose to = editor_.pose(*selected);
  static const std::map<int, std::pair<Vec3 CameraAxes::*, double>> kMoves = {
      {GUIEventAdapter::KEY_Left, {&CameraAxes::right, -1}},
      {GUIEventAdapter::KEY_Right, {&CameraAxes::right, 1}},
      {GUIEventAdapter::KEY_Up, {&CameraAxes::up, 1}},
      {GUIEventAdapter::KEY_Down, {&CameraAxes::up, -1}},
      {GUIEventAdapter::KEY_Page_Up, {&CameraAxes::back, 1}},
      {GUIEventAdapter::KEY_Page_Down, {&CameraAxes::back, -1}}};
  const int key = event.getKey();
  if (const auto move = kMoves.find(key); move != kMoves.end())
    to.translation_mm = to.translation_mm + (move->second.second * step) * (axes.*move->second.first);
  else  // '[' and '{' turn one way, ']' and '}' the other
    to = rotatedAbout(to, editor_.centre(*selected), axes.back, key == '[' || key == '{' ? step : -step);
  editor_.moveSelected(to);
  return true;
}

bool BoneInteraction::handle(const GUIEventAdapter& event, osgGA::GUIActionAdapter& /*action*/) {
  switch (event.getEventType()) {
    case GUIEventAdapter::FRAME:
      update();
      return false;
    case GUIEventAdapter::RESIZE:
      // The overlay covers the first screen, which may be a part of its window.
      if (const osg::Viewport* v = camera_->getViewport())
        hud_.resize(static_cast<int>(v->width()), static_cast<int>(v->height()));
      return false;
    case GUIEventAdapter::PUSH: {
      const bool left = event.getButton() == GUIEventAdapter::LEFT_MOUSE_BUTTON;
      const bool right = event.getButton() == GUIEventAdapter::RIGHT_MOUSE_BUTTON;
      pressed_plain_ = left && !ctrlHeld(event) && !shiftHeld(event);
      const osgkit::MousePointer pointer = osgkit::mousePointer(event, camera_.get());
      press_x_ = pointer.x;
      press_y_ = pointer.y;
      if (left && ctrlHeld(event)) return startDrag(Drag::InViewPlane, event);
      if (left && shiftHeld(event)) return startDrag(Drag::Rotate, event);
      if (right && ctrlHeld(event)) return startDrag(Drag::AlongView, event);
      return false;
    }
    case GUIEventAdapter::DRAG: {
      if (drag_ == Drag::None || !editor_.moving()) return false;
      const osgkit::MousePointer pointer = osgkit::mousePointer(event, camera_.get(), drag_camera_.get());
      const double x = pointer.x, y = pointer.y;
      const CameraFrame camera = cameraFrame();
      Pose to = drag_start_pose_;
      if (drag_ == Drag::InViewPlane) {
        to = translatedInViewPlane(drag_start_pose_, drag_anchor_, press_x_, press_y_, x, y, camera);
      } else if (drag_ == Drag::Rotate) {
        const Vec3 centre = drag_start_pose_.apply(editor_.localCentre(*editor_.moving()));
        to = rotatedByDrag(drag_start_pose_, centre, x - press_x_, y - press_y_, kRotateDegreesPerUnit, camera);
      } else {
        to = translatedAlongView(drag_start_pose_, (y - press_y_) * kDepthMmPerUnit, camera);
      }
      editor_.updateMove(to);
      return true;
    }
    case GUIEventAdapter::RELEASE: {
      if (drag_ != Drag::None) {
        drag_ = Drag::None;
        editor_.finishMove();
        return true;
      }
      const osgkit::MousePointer pointer = osgkit::mousePointer(event, camera_.get());
      const bool click = pressed_plain_ && std::hypot(pointer.x - press_x_, pointer.y - press_y_) < kClickTolerance;
      pressed_plain_ = false;
      if (click) {
        const auto pick = osgkit::pickBone(*pointer.camera, graph_, pointer.x, pointer.y);
        if (measuring_) {
          if (pick) measureAt(*pick);
        } else if (pick && editor_.locked(pick->bone)) {
          editor_.select(std::nullopt);
          say(editor_.name(pick->bone) + " is locked (L unlocks every bone)");
        } else {
          editor_.select(pick ? std::optional<size_t>(pick->bone) : std::nullopt);
        }
      }
      return false;
    }
    case GUIEventAdapter::SCROLL: {
      if (!ctrlHeld(event) || !editor_.selected()) return false;
      const double mm = event.getScrollingMotion() == GUIEventAdapter::SCROLL_UP ? kWheelStepMm : -kWheelStepMm;
      editor_.moveSelected(translatedAlongView(editor_.pose(*editor_.selected()), mm, cameraFrame()));
      return true;
    }
    case GUIEventAdapter::KEYDOWN:
      return handleKey(event);
    default:
      return false;
  }
}

}  // namespace osteon::viewer
