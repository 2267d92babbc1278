#pragma once
// The mouse and keys on the bones: the osgGA translator in front of the editing
// model. It picks, and turns drags (translate in the screen plane, along the
// view, rotate about the bone's centre), key nudges, undo, redo, reset, save and
// load into editor calls. Each frame it hands changed poses to the proximity
// worker and shows its newest finished report; it never waits for one (except
// waitForProximity, for screenshots). The overlay's status line follows the editor.

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <osg/Camera>
#include <osgGA/GUIEventHandler>

#include "BoneDrag.h"
#include "collision/ProximityWorker.h"
#include "common/Expected.h"
#include "editing/BoneEditor.h"
#include "osgkit/BonePicking.h"
#include "osgkit/Hud.h"
#include "osgkit/InteractiveBoneGraph.h"

namespace osteon::viewer {

// The viewer's help panel: every mouse gesture and key (BoneInteraction's rows).
const std::string& viewerHelpText();

class BoneInteraction : public osgGA::GUIEventHandler, public editing::EditorObserver {
 public:
  // `camera` is the one the user looks through (its matrices drive picking and
  // dragging); with several screens, the mouse works through the camera of the
  // screen it is on (the event's pointer data), else through this one.
  // `placements_file` is where Ctrl+S saves and Ctrl+L loads. The editor, the
  // graph (following the editor), the overlay and the worker must outlive this.
  BoneInteraction(editing::BoneEditor& editor, osgkit::InteractiveBoneGraph& graph, osgkit::Hud& hud,
                  collision::ProximityWorker& worker, osg::Camera& camera, std::filesystem::path placements_file);
  ~BoneInteraction() override;

  bool handle(const osgGA::GUIEventAdapter& event, osgGA::GUIActionAdapter& action) override;

  // Ctrl+S and Ctrl+L, saying on the overlay what happened.
  Status savePlacements();
  Status loadPlacements();

  // Esc calls `quit`; with unsaved moves, only a second Esc in a row does, after the
  // overlay says how to save them.
  void onQuit(std::function<void()> quit) { quit_ = std::move(quit); }
  // The user chose to quit with unsaved moves (Esc twice): nothing to keep for them.
  bool quitWithoutSaving() const { return quit_without_saving_; }

  // A message on the status line, after the selection and the history, until the next.
  void say(const std::string& message);

  // Once per frame: submits changed poses, shows the newest finished report.
  void update();
  // Blocks until the report for the current poses is shown.
  std::shared_ptr<const collision::TimedReport> waitForProximity();
  std::shared_ptr<const collision::TimedReport> shownReport() const { return shown_; }

  // A stylus press on a bone: in measuring mode, one point of a measurement (and
  // true); otherwise false, the stylus grabs.
  bool takeStylusPress(const osgkit::Pick& pick);

  // The help panel's text, written from the same rows as the key handler dispatches through.
  static const std::string& helpText();

  void posesChanged(const std::vector<size_t>& bones) override;
  void selectionChanged(std::optional<size_t> bone) override;
  void historyChanged() override;
  void measurementsChanged() override;

 private:
  enum class Drag { None, InViewPlane, AlongView, Rotate };

  CameraFrame cameraFrame() const;  // of the camera the current or last drag started on
  bool startDrag(Drag mode, const osgGA::GUIEventAdapter& event);
  // A key (with Ctrl or without) and what it runs; true: the key was the viewer's.
  struct KeyChord {
    int key;
    bool ctrl;
    bool (BoneInteraction::*run)(const osgGA::GUIEventAdapter& event);
  };
  struct KeyRow;
  static const std::vector<KeyRow>& keyRows();
  bool handleKey(const osgGA::GUIEventAdapter& event);
  bool quitKey(const osgGA::GUIEventAdapter& event);
  bool undoKey(const osgGA::GUIEventAdapter& event);
  bool redoKey(const osgGA::GUIEventAdapter& event);
  bool saveKey(const osgGA::GUIEventAdapter& event);
  bool loadKey(const osgGA::GUIEventAdapter& event);
  bool selectNextKey(const osgGA::GUIEventAdapter& event);
  bool helpKey(const osgGA::GUIEventAdapter& event);
  bool resetSelectedKey(const osgGA::GUIEventAdapter& event);
  bool resetAllKey(const osgGA::GUIEventAdapter& event);
  bool lockKey(const osgGA::GUIEventAdapter& event);
  bool unlockAllKey(const osgGA::GUIEventAdapter& event);
  bool measureKey(const osgGA::GUIEventAdapter& event);
  bool clearMeasurementsKey(const osgGA::GUIEventAdapter& event);
  bool rulerKey(const osgGA::GUIEventAdapter& event);
  bool nudgeKey(const osgGA::GUIEventAdapter& event);
  void undo();  // saying so when there is nothing to undo
  void redo();
  void refreshStatus();
  void measureAt(const osgkit::Pick& pick);  // the first or the second point of a measurement

  editing::BoneEditor& editor_;
  osgkit::InteractiveBoneGraph& graph_;
  osgkit::Hud& hud_;
  collision::ProximityWorker& worker_;
  osg::ref_ptr<osg::Camera> camera_;
  osg::ref_ptr<osg::Camera> drag_camera_;
  std::filesystem::path placements_file_;
  std::string message_;
  std::function<void()> quit_;
  bool quit_asked_ = false;      // the last key was an Esc that asked about unsaved moves
  bool quit_was_asked_ = false;  // … as the key being handled came
  bool quit_without_saving_ = false;

  uint64_t submitted_version_ = 0, submitted_generation_ = 0;
  std::shared_ptr<const collision::TimedReport> shown_;

  Drag drag_ = Drag::None;
  Pose drag_start_pose_;
  Vec3 drag_anchor_{0, 0, 0};
  double press_x_ = 0, press_y_ = 0;
  bool pressed_plain_ = false;
  bool measuring_ = false;
  std::optional<std::pair<size_t, Vec3>> measure_from_;  // the first point: its bone, as segmented
};

}  // namespace osteon::viewer
