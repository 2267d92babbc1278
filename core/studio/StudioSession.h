#pragma once
// One studio session: a prepared CT, its seeds (SeedSession) and its labels
// (LabelEditor), with one undo history across both, and the log of what the user
// did. Every user action comes in as a formats::StudioAction, from the window or
// from a script, so the log is a studio script that replays the session.
//
// Positions are LPS mm. Not thread-safe: one thread drives a session; long
// actions (find seeds, segment) report progress and may be run by a worker that
// owns the session while they run.

#include <cstdio>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/Expected.h"
#include "common/Progress.h"
#include "formats/StudioScript.h"
#include "labelling/LabelEditor.h"
#include "segmentation/BoundaryConfidence.h"
#include "segmentation/SeedSession.h"
#include "segmentation/Segmenter.h"

namespace osteon::studio {

class StudioSession {
 public:
  // Smooths the CT and masks the body (segmentation::prepareCt); the labels start
  // empty. `fingerprint` names the CT in the session file (fingerprintOf); without
  // one it is computed, with no path.
  static Expected<std::unique_ptr<StudioSession>> open(const CtVolume& ct,
                                                       const segmentation::SegmentationParams& params,
                                                       std::optional<formats::CtFingerprint> fingerprint = std::nullopt,
                                                       const ProgressFn& progress = {});

  // The session file: its CT's fingerprint and the log. Saving it after every
  // action loses at most the action under way when the process is killed.
  // `view`, when given, is what the studio's views show (the session has none of its own).
  formats::StudioSessionFile sessionFile(std::optional<formats::StudioViewState> view = std::nullopt) const {
    return {fingerprint_, log_, std::move(view)};
  }
  Status saveSession(const std::filesystem::path& path,
                     std::optional<formats::StudioViewState> view = std::nullopt) const;

  // Does what the action says; the summary is what the status line shows ("accept
  // 7 seeds into femur"). An action that fails changes nothing and is not logged.
  Expected<std::string> perform(const formats::StudioAction& action, const ProgressFn& progress = {});

  // Undo and redo are actions too (kinds Undo and Redo: the newest step of either
  // the seeds or the labels), so the log holds them.
  // The steps undo would revert, oldest first, seeds and labels in the order done.
  std::vector<std::string> historyNames() const;
  // Every action that changed the session (saves are not logged), in order.
  const std::vector<formats::StudioAction>& log() const { return log_; }

  const segmentation::PreparedCt& ct() const { return ct_; }
  const segmentation::SegmentationParams& params() const { return params_; }
  const segmentation::SeedSession& seeds() const { return *seeds_; }
  const LabelledVolume& labels() const { return labels_.labels(); }
  uint64_t labelsVersion() const { return labels_.version(); }  // changes with every edit, undo and redo
  // The last segmentation's per-bone table and warnings; none before the first.
  const std::optional<segmentation::SegmentationResult>& lastSegmentation() const { return last_segmentation_; }
  // The confidence action's result while the labels are as it saw them; null
  // before it and after any change of the labels.
  const segmentation::BoundaryConfidence* confidence() const {
    return confidence_ && confidence_version_ == labels_.version() ? &*confidence_ : nullptr;
  }

 private:
  enum class Kind { Seeds, Labels };
  StudioSession(segmentation::PreparedCt ct, const segmentation::SegmentationParams& params);
  bool undo();
  bool redo();
  // The newest step of `from` undone (or redone) in its model and moved onto `to`.
  bool moveStep(std::vector<Kind>& from, std::vector<Kind>& to, bool undoing);
  friend struct SessionActions;  // each action's handler (detail/SessionActions.cpp)
  Expected<std::string> segment(const formats::StudioAction& action, const ProgressFn& progress);
  // set_threshold: the bone grown again from its accepted seeds at its own lower threshold.
  Expected<std::string> regrowAtThreshold(const formats::StudioAction& action, const ProgressFn& progress);
  // A label edit's name, its step noted when the labels' history grew past `labels_before`.
  Expected<std::string> labelStepSaid(Expected<labelling::EditSummary> edit, size_t labels_before);
  // Notes a step of `kind` when its history grew past `before`.
  void noteStep(Kind kind, size_t before);
  // The one bone whose accepted seeds changed since the last segmentation, when
  // the labels are as it left them and the bones are the same; none otherwise.
  std::optional<std::string> onlyBoneChangedSinceSegment() const;
  // The voxels `bone` would have grown alone from its accepted seeds (1 inside).
  Expected<std::vector<uint8_t>> growAlone(const std::string& bone, const segmentation::SegmentationParams& params,
                                           const ProgressFn& progress) const;
  void noteSegmented();  // the seeds and labels a later segment compares against
  Expected<std::string> computeConfidence(const ProgressFn& progress);

  segmentation::PreparedCt ct_;
  segmentation::SegmentationParams params_;
  segmentation::SegmentationParams search_params_;  // the seed search's thresholds
  std::unique_ptr<segmentation::SeedSession> seeds_;
  labelling::LabelEditor labels_;
  std::optional<segmentation::SegmentationResult> last_segmentation_;
  std::optional<segmentation::BoundaryConfidence> confidence_;
  uint64_t confidence_version_ = 0;        // the labels' version it was computed on
  std::vector<BoneSeeds> segmented_from_;  // the accepted seeds the labels were grown from
  uint64_t segmented_version_ = 0;         // the labels' version then
  std::vector<Kind> done_, undone_;
  std::vector<formats::StudioAction> log_;
  formats::CtFingerprint fingerprint_;
};

// Where the CT came from, its grid and the FNV-1a checksum of its voxels.
formats::CtFingerprint fingerprintOf(const CtVolume& ct, const std::filesystem::path& path);
// Refuses, naming the session file, a CT that is not the one the session was made on.
Status checkSameCt(const formats::CtFingerprint& saved, const formats::CtFingerprint& now,
                   const std::filesystem::path& session_file);

// "step 3 (accept_near)" for the action at index n of a script.
std::string stepName(size_t n, const formats::StudioAction& action);

// How each step of a script runs, and what follows it. Unset: the session
// performs the step (with the progress given), and nothing follows.
struct StudioScriptHooks {
  std::function<Expected<std::string>(const formats::StudioAction&)> perform;  // e.g. the view's actions to the view
  std::function<Status()> after_step;  // e.g. the session saved, so a killed run loses one action at most
};

// Runs the actions in order; `said` gets each one's summary as "step N (name):
// summary". The first that fails stops the run with its error, naming the
// script and the step; so does a failing after_step.
Status runStudioScript(StudioSession& session, const std::vector<formats::StudioAction>& actions,
                       const std::string& script_name, const std::function<void(const std::string&)>& said,
                       const ProgressFn& progress = {}, const StudioScriptHooks& hooks = {});

}  // namespace osteon::studio
