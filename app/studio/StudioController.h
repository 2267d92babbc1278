#pragma once
// What the studio's window does with the user's input, apart from drawing it:
// the session's actions (quick ones at once; finding seeds and segmenting on a
// worker thread, with progress and Cancel, while the window keeps drawing), the
// view's actions, the bone that new seeds go to, the status line, and the
// session file saved after every action.

#include <array>
#include <atomic>
#include <filesystem>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "StudioView.h"
#include "formats/StudioScript.h"
#include "studio/StudioSession.h"

namespace osteon::studio_app {

// Where the window saves its work: beside the CT, named after it
// (knee.nrrd → knee.seg.nrrd, knee.mrk.json, knee.session.json).
struct StudioFiles {
  std::filesystem::path labels, seeds, session;
};
StudioFiles studioFilesBeside(const std::filesystem::path& input);

// What a left click or drag on a slice does: validate, add, move and box-select
// seeds; paint or erase labels with the brush; give the clicked connected piece
// to the current bone; cut a bone in two along the line dragged.
enum class StudioTool { Seeds, Paint, Erase, Piece, Cut };
struct BrushSettings {
  double radius_mm = 3;
  bool sphere = false;  // false: a disc in the slice under the mouse
  // Paint's masks (labelling/BrushMasks.h), by key: on or off, and a range's values.
  struct Mask {
    bool on = false;
    std::array<int, 2> range{0, 0};
  };
  std::map<std::string, Mask> masks = initialMasks();
  static std::map<std::string, Mask> initialMasks();
  // The masks on, as a paint step names them.
  labelling::BrushMaskUses masksOn() const;
};

struct WorkProgress {
  std::string action;  // "find seeds", "segment"
  std::string stage;   // as the pipeline names it
  double fraction = 0;
  double seconds = 0;
};

class StudioController {
 public:
  StudioController(studio::StudioSession& session, StudioView& view, StudioFiles files);
  ~StudioController();  // a running action is cancelled and joined
  StudioController(const StudioController&) = delete;
  StudioController& operator=(const StudioController&) = delete;

  // Does the action: the view's and the quick ones at once, find_seeds and
  // segment on the worker. Refused, with a word on the status line, while the
  // worker runs.
  void request(const formats::StudioAction& action);
  // Each frame: takes a finished worker's result onto the status line.
  void poll();
  // The session file beside the CT (files().session), with the view as it is now;
  // nothing without one. Saved after every action and when the window closes.
  Status saveSession() const;
  // Everything the user has, saved to files(): the labels (when there are any),
  // the seeds and the session; the status line says where (Ctrl+S in either view).
  void saveAll();
  // Save as…: everything saved into `folder` (made when missing), which keeps the
  // work from now on (the session after every action, Ctrl+S); a folder that cannot
  // be written is said on the status line and nothing moves.
  void saveAllIn(const std::filesystem::path& folder);
  // Build models (M): refused, with a word, while a worker runs or there are no
  // bones; once asked for, the window closes for the handling view when the meshes
  // of the labels as they are are made (StudioWindow.h). A new window starts without.
  void requestBuildModels();
  bool buildModelsRequested() const { return build_models_; }
  void forgetBuildModels() { build_models_ = false; }
  // Whether the labels changed since they were last saved (Ctrl+S, or markLabelsSaved).
  bool labelsUnsaved() const;
  void markLabelsSaved() { saved_labels_version_ = session_.labelsVersion(); }  // as the file beside the CT holds them
  bool busy() const { return busy_; }
  WorkProgress progress() const;
  void cancel() { cancel_requested_ = true; }

  const std::string& status() const { return status_; }
  void say(std::string message) { status_ = std::move(message); }

  // What changed since the last call: the slice images need drawing again, the
  // labels meshing again.
  bool takeSlicesChanged() { return std::exchange(slices_changed_, false); }
  bool takeLabelsChanged() { return std::exchange(labels_changed_, false); }
  void viewChanged() { slices_changed_ = true; }
  // Both, for a window that opens on the session and draws it all anew.
  void showAllAgain() { slices_changed_ = labels_changed_ = true; }

  StudioTool tool() const { return tool_; }
  void setTool(StudioTool tool) { tool_ = tool; }
  BrushSettings& brush() { return brush_; }

  // The bone that accepted and added seeds, and paint, go to: the one the
  // session's log last gave seeds or voxels to, else "bone-1" until named.
  const std::string& currentBone() const { return current_bone_; }
  void setCurrentBone(std::string name) { current_bone_ = std::move(name); }
  // The bones the user has: of accepted seeds and of labels, each once, in order.
  std::vector<std::string> boneNames() const;

  // Not while busy(): the worker owns the session then.
  const studio::StudioSession& session() const { return session_; }
  StudioView& view() { return view_; }
  const StudioFiles& files() const { return files_; }

 private:
  void finish(const formats::StudioAction& action, const Expected<std::string>& said);
  void runOnWorker(const formats::StudioAction& action, const std::string& name);

  studio::StudioSession& session_;
  StudioView& view_;
  StudioFiles files_;
  uint64_t saved_labels_version_ = 0;  // the labels' version last saved; 0: not since this session's edits
  bool build_models_ = false;          // Build models asked for in this window
  std::string status_ = "ready";
  std::string current_bone_ = "bone-1";
  StudioTool tool_ = StudioTool::Seeds;
  BrushSettings brush_;
  bool slices_changed_ = true, labels_changed_ = true;

  std::thread worker_;
  std::atomic<bool> busy_{false}, done_{false}, cancel_requested_{false};
  mutable std::mutex progress_mutex_;
  WorkProgress progress_;
  formats::StudioAction running_;
  std::optional<Expected<std::string>> result_;
};

}  // namespace osteon::studio_app
