#pragma once
// What the user does to the bones: pick, select, drag (translate in the screen
// plane, along the view, rotate about the bone's centre), nudge with keys, undo,
// redo, reset, save and load the scene file. Each frame it hands changed poses to
// the proximity worker and shows its newest finished report; it never waits for
// one (except waitForProximity, for screenshots).

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <osg/Camera>
#include <osgGA/GUIEventHandler>

#include "BoneDrag.h"
#include "PoseHistory.h"
#include "collision/ProximityWorker.h"
#include "common/Expected.h"
#include "io/SceneFile.h"
#include "osgkit/Hud.h"
#include "osgkit/InteractiveScene.h"

namespace osteon::viewer {

class BoneInteraction : public osgGA::GUIEventHandler {
 public:
  // `camera` is the one the user looks through (its matrices drive picking and
  // dragging); with several screens, the mouse works through the camera of the
  // screen it is on (the event's pointer data), else through this one.
  // `scene_file` is where Ctrl+S saves and Ctrl+L loads.
  BoneInteraction(osgkit::InteractiveScene& scene, osgkit::Hud& hud, collision::ProximityWorker& worker,
                  osg::Camera& camera, std::filesystem::path scene_file);

  bool handle(const osgGA::GUIEventAdapter& event, osgGA::GUIActionAdapter& action) override;

  const std::vector<Pose>& poses() const { return poses_; }
  std::optional<size_t> selected() const { return selected_; }
  void select(std::optional<size_t> bone);
  // Places bones as one undoable step.
  void applyStep(const PoseStep& step, bool use_after);
  void selectNext();
  // Moves a bone without recording (a drag in progress), and records the whole
  // move from `before` as one step when it ends.
  void placeBone(size_t bone, const Pose& pose);
  void recordMove(size_t bone, const Pose& before);
  void undo();
  void redo();
  void resetSelected();
  void resetAll();
  std::vector<io::BonePlacement> placements() const;  // every bone by name, as placed now
  Status saveScene();
  // Bones the file does not list go back to their pose as segmented. Nothing
  // changes when the file is refused.
  Status loadScene();
  const PoseHistory& history() const { return history_; }

  // Once per frame: submits changed poses, shows the newest finished report.
  void update();
  // Blocks until the report for the current poses is shown.
  std::shared_ptr<const collision::TimedReport> waitForProximity();
  std::shared_ptr<const collision::TimedReport> shownReport() const { return shown_; }

 private:
  enum class Drag { None, InViewPlane, AlongView, Rotate };

  CameraFrame cameraFrame() const;  // of the camera the current or last drag started on
  Vec3 centreWorld(size_t bone) const;
  void setPose(size_t bone, const Pose& pose);
  void perform(const PoseStep& step);  // applies it as one undoable step
  void move(const Pose& to);           // the selected bone, as one step
  bool startDrag(Drag mode, const osgGA::GUIEventAdapter& event);
  bool handleKey(const osgGA::GUIEventAdapter& event);
  void refreshStatus();
  void say(const std::string& message);

  osgkit::InteractiveScene& scene_;
  osgkit::Hud& hud_;
  collision::ProximityWorker& worker_;
  osg::ref_ptr<osg::Camera> camera_;
  osg::ref_ptr<osg::Camera> drag_camera_;
  std::filesystem::path scene_file_;
  std::vector<Pose> poses_;
  std::optional<size_t> selected_;
  PoseHistory history_;
  std::string message_;

  uint64_t poses_version_ = 1, submitted_version_ = 0, submitted_generation_ = 0;
  std::shared_ptr<const collision::TimedReport> shown_;

  Drag drag_ = Drag::None;
  Pose drag_start_pose_;
  Vec3 drag_anchor_{0, 0, 0};
  double press_x_ = 0, press_y_ = 0, last_y_ = 0;
  bool pressed_plain_ = false;
};

}  // namespace osteon::viewer
