#include "BoneInteraction.h"

#include <cctype>
#include <cmath>
#include <cstdio>

#include "MousePointer.h"
#include "io/SceneFile.h"
#include "osgkit/BonePicking.h"

namespace osteon::viewer {
namespace {

using osgGA::GUIEventAdapter;

constexpr double kClickTolerance = 0.01;     // NDC: a press and release closer than this is a click
constexpr double kRotateDegreesPerUnit = 180;  // a drag across half the window turns 180°
constexpr double kDepthMmPerUnit = 100;
constexpr double kWheelStepMm = 2;

bool ctrlHeld(const GUIEventAdapter& e) { return e.getModKeyMask() & GUIEventAdapter::MODKEY_CTRL; }
bool shiftHeld(const GUIEventAdapter& e) { return e.getModKeyMask() & GUIEventAdapter::MODKEY_SHIFT; }

}  // namespace

BoneInteraction::BoneInteraction(osgkit::InteractiveScene& scene, osgkit::Hud& hud, collision::ProximityWorker& worker,
                                 osg::Camera& camera, std::filesystem::path scene_file)
    : scene_(scene),
      hud_(hud),
      worker_(worker),
      camera_(&camera),
      scene_file_(std::move(scene_file)),
      poses_(scene.boneCount()) {
  refreshStatus();
}

CameraFrame BoneInteraction::cameraFrame() const {
  const osg::Camera& camera = drag_camera_ ? *drag_camera_ : *camera_;
  return {camera.getViewMatrix(), camera.getProjectionMatrix()};
}

Vec3 BoneInteraction::centreWorld(size_t bone) const { return poses_[bone].apply(scene_.localCentre(bone)); }

void BoneInteraction::setPose(size_t bone, const Pose& pose) {
  poses_[bone] = pose;
  scene_.setPose(bone, pose);
  ++poses_version_;
}

void BoneInteraction::select(std::optional<size_t> bone) {
  selected_ = bone;
  scene_.setSelected(bone);
  if (shown_) scene_.showProximity(shown_->report, selected_);
  refreshStatus();
}

void BoneInteraction::selectNext() {
  if (scene_.boneCount() == 0) return;
  select(selected_ ? (*selected_ + 1) % scene_.boneCount() : 0);
}

void BoneInteraction::placeBone(size_t bone, const Pose& pose) {
  setPose(bone, pose);
  refreshStatus();
}

void BoneInteraction::recordMove(size_t bone, const Pose& before) {
  history_.record({{bone, before, poses_[bone]}});
  refreshStatus();
}

void BoneInteraction::applyStep(const PoseStep& step, bool use_after) {
  for (const BoneMove& m : step) setPose(m.bone, use_after ? m.after : m.before);
}

void BoneInteraction::perform(const PoseStep& step) {
  applyStep(step, true);
  history_.record(step);
  refreshStatus();
}

void BoneInteraction::move(const Pose& to) {
  if (selected_) perform({{*selected_, poses_[*selected_], to}});
}

void BoneInteraction::undo() {
  if (auto step = history_.undo()) applyStep(*step, false);
  else say("nothing to undo");
  refreshStatus();
}

void BoneInteraction::redo() {
  if (auto step = history_.redo()) applyStep(*step, true);
  else say("nothing to redo");
  refreshStatus();
}

void BoneInteraction::resetSelected() { move(Pose{}); }

void BoneInteraction::resetAll() {
  PoseStep step;
  for (size_t b = 0; b < poses_.size(); ++b) step.push_back({b, poses_[b], Pose{}});
  perform(step);
}

std::vector<io::BonePlacement> BoneInteraction::placements() const {
  std::vector<io::BonePlacement> placements;
  for (size_t b = 0; b < poses_.size(); ++b) placements.push_back({scene_.name(b), poses_[b]});
  return placements;
}

Status BoneInteraction::saveScene() {
  Status status = io::writeScene(placements(), scene_file_);
  say(status ? "saved " + scene_file_.string() : status.error().message);
  return status;
}

Status BoneInteraction::loadScene() {
  auto placements = io::readScene(scene_file_);
  if (!placements) {
    say(placements.error().message);
    return placements.error();
  }
  PoseStep step;
  for (size_t b = 0; b < poses_.size(); ++b) step.push_back({b, poses_[b], Pose{}});
  for (const io::BonePlacement& p : *placements) {
    size_t b = 0;
    while (b < poses_.size() && scene_.name(b) != p.name) ++b;
    if (b == poses_.size()) {
      const Error error{ErrorKind::BadInput, scene_file_.string() + ": bone '" + p.name + "' is not in this scene"};
      say(error.message);
      return error;
    }
    step[b].after = p.pose;
  }
  message_ = "loaded " + scene_file_.string();
  perform(step);
  return {};
}

void BoneInteraction::update() {
  if (submitted_version_ != poses_version_) {
    submitted_generation_ = worker_.submit(poses_);
    submitted_version_ = poses_version_;
  }
  auto latest = worker_.latest();
  if (latest && latest != shown_) {
    shown_ = latest;
    scene_.showProximity(latest->report, selected_);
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
  if (selected_) {
    const size_t b = *selected_;
    const double moved = norm(centreWorld(b) - scene_.localCentre(b));
    char line[200];
    std::snprintf(line, sizeof line, "selected: %s (moved %.1f mm, turned %.1f deg)", scene_.name(b).c_str(), moved,
                  rotationAngle(poses_[b].rotation) * 180 / M_PI);
    status = line;
  } else {
    status = "no bone selected: click one";
  }
  status += "   undo " + std::to_string(history_.undoCount()) + ", redo " + std::to_string(history_.redoCount());
  if (!message_.empty()) status += "   " + message_;
  hud_.showStatus(status);
}

bool BoneInteraction::startDrag(Drag mode, const GUIEventAdapter& event) {
  const MousePointer pointer = mousePointer(event, camera_.get());
  const auto pick = osgkit::pickBone(*pointer.camera, scene_, pointer.x, pointer.y);
  if (pick) {
    if (selected_ != pick->bone) select(pick->bone);
    drag_anchor_ = pick->point_world;
  } else if (selected_) {
    drag_anchor_ = centreWorld(*selected_);
  } else {
    return false;  // nothing to move: the camera may have the event
  }
  drag_ = mode;
  drag_camera_ = pointer.camera;
  drag_start_pose_ = poses_[*selected_];
  press_x_ = pointer.x;
  press_y_ = last_y_ = pointer.y;
  return true;
}

bool BoneInteraction::handleKey(const GUIEventAdapter& event) {
  const int key = event.getUnmodifiedKey() ? event.getUnmodifiedKey() : event.getKey();
  if (ctrlHeld(event)) {
    switch (std::tolower(key)) {
      case 'z': shiftHeld(event) ? redo() : undo(); return true;
      case 'y': redo(); return true;
      case 's': (void)saveScene(); return true;
      case 'l': (void)loadScene(); return true;
      default: return false;
    }
  }
  switch (event.getKey()) {
    case GUIEventAdapter::KEY_Tab:
      selectNext();
      return true;
    case 'h': hud_.setHelpVisible(!hud_.helpVisible()); return true;
    case 'r': resetSelected(); return true;
    case 'R': resetAll(); return true;
    default: break;
  }
  if (!selected_) return false;
  const CameraAxes axes = cameraAxes(cameraFrame());
  const double step = shiftHeld(event) ? 0.1 : 1.0;
  Pose to = poses_[*selected_];
  switch (event.getKey()) {
    case GUIEventAdapter::KEY_Left: to.translation_mm = to.translation_mm - step * axes.right; break;
    case GUIEventAdapter::KEY_Right: to.translation_mm = to.translation_mm + step * axes.right; break;
    case GUIEventAdapter::KEY_Up: to.translation_mm = to.translation_mm + step * axes.up; break;
    case GUIEventAdapter::KEY_Down: to.translation_mm = to.translation_mm - step * axes.up; break;
    case GUIEventAdapter::KEY_Page_Up: to.translation_mm = to.translation_mm + step * axes.back; break;
    case GUIEventAdapter::KEY_Page_Down: to.translation_mm = to.translation_mm - step * axes.back; break;
    case '[': case '{': to = rotatedAbout(to, centreWorld(*selected_), axes.back, step); break;
    case ']': case '}': to = rotatedAbout(to, centreWorld(*selected_), axes.back, -step); break;
    default: return false;
  }
  move(to);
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
      const MousePointer pointer = mousePointer(event, camera_.get());
      press_x_ = pointer.x;
      press_y_ = pointer.y;
      if (left && ctrlHeld(event)) return startDrag(Drag::InViewPlane, event);
      if (left && shiftHeld(event)) return startDrag(Drag::Rotate, event);
      if (right && ctrlHeld(event)) return startDrag(Drag::AlongView, event);
      return false;
    }
    case GUIEventAdapter::DRAG: {
      if (drag_ == Drag::None || !selected_) return false;
      const MousePointer pointer = mousePointer(event, camera_.get(), drag_camera_.get());
      const double x = pointer.x, y = pointer.y;
      const CameraFrame camera = cameraFrame();
      Pose to = drag_start_pose_;
      if (drag_ == Drag::InViewPlane) {
        to = translatedInViewPlane(drag_start_pose_, drag_anchor_, press_x_, press_y_, x, y, camera);
      } else if (drag_ == Drag::Rotate) {
        const Vec3 centre = drag_start_pose_.apply(scene_.localCentre(*selected_));
        to = rotatedByDrag(drag_start_pose_, centre, x - press_x_, y - press_y_, kRotateDegreesPerUnit, camera);
      } else {
        to = translatedAlongView(drag_start_pose_, (y - press_y_) * kDepthMmPerUnit, camera);
      }
      setPose(*selected_, to);
      refreshStatus();
      return true;
    }
    case GUIEventAdapter::RELEASE: {
      if (drag_ != Drag::None) {
        drag_ = Drag::None;
        if (selected_) recordMove(*selected_, drag_start_pose_);
        return true;
      }
      const MousePointer pointer = mousePointer(event, camera_.get());
      const bool click = pressed_plain_ && std::hypot(pointer.x - press_x_, pointer.y - press_y_) < kClickTolerance;
      pressed_plain_ = false;
      if (click) {
        const auto pick = osgkit::pickBone(*pointer.camera, scene_, pointer.x, pointer.y);
        select(pick ? std::optional<size_t>(pick->bone) : std::nullopt);
      }
      return false;
    }
    case GUIEventAdapter::SCROLL: {
      if (!ctrlHeld(event) || !selected_) return false;
      const double mm = event.getScrollingMotion() == GUIEventAdapter::SCROLL_UP ? kWheelStepMm : -kWheelStepMm;
      move(translatedAlongView(poses_[*selected_], mm, cameraFrame()));
      return true;
    }
    case GUIEventAdapter::KEYDOWN:
      return handleKey(event);
    default:
      return false;
  }
}

}  // namespace osteon::viewer
