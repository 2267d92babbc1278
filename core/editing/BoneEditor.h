#pragma once
// The editing model: the bones' poses, the selection, undo and redo as pose
// commands, and the bones' placements. No file I/O (app/viewer/PlacementsSaving.h
// saves and loads them), no OpenSceneGraph and no events: the viewer's mouse and
// key handler, the stylus and scene scripts all drive one editor, and its
// observers (the bone graph, the overlay) follow it.
//
// Poses are LPS mm: world = rotation · p + translation, p a bone's point as
// segmented. Bone indices run from 0 to boneCount() − 1; an index out of range
// is a programming error (asserted). Not thread-safe: one thread (the viewer's)
// drives an editor, and its observers are called on that thread.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "common/Expected.h"
#include "common/Pose.h"
#include "common/ScenePlacements.h"
#include "editing/CommandHistory.h"

namespace osteon::editing {

struct EditedBone {
  std::string name;         // unique among the editor's bones
  Vec3 centre_mm{0, 0, 0};  // what it turns about, as segmented (LPS mm)
};

// A distance the user measured: a point on each of two bones (maybe the same
// one), as segmented, so that it follows the bones as they move.
struct Measurement {
  size_t from_bone = 0, to_bone = 0;
  Vec3 from_mm{0, 0, 0}, to_mm{0, 0, 0};
};

// Told of every change, after it is made. Observers must outlive the editor's
// changes or remove themselves first.
class EditorObserver {
 public:
  virtual ~EditorObserver() = default;
  virtual void posesChanged(const std::vector<size_t>& /*bones*/) {}
  virtual void selectionChanged(std::optional<size_t> /*bone*/) {}
  virtual void historyChanged() {}  // a command recorded, undone or redone
  virtual void measurementsChanged() {}
};

class BoneEditor {
 public:
  // Every bone starts as segmented (the identity pose), none selected.
  explicit BoneEditor(std::vector<EditedBone> bones);

  size_t boneCount() const { return bones_.size(); }
  const std::string& name(size_t bone) const;
  std::optional<size_t> boneNamed(const std::string& name) const;
  const Vec3& localCentre(size_t bone) const;
  Vec3 centre(size_t bone) const;  // as placed now
  const Pose& pose(size_t bone) const;
  const std::vector<Pose>& poses() const { return poses_; }
  // Grows with every change of any pose: a cheap "has anything moved" test.
  uint64_t posesVersion() const { return poses_version_; }

  std::optional<size_t> selected() const { return selected_; }
  void select(std::optional<size_t> bone);
  void selectNext();  // wraps around; the first bone when none is selected

  // Applies each move's `after` and records the command as one undo step.
  void perform(const PoseCommand& command);
  // Poses a script sets (a scene's steps): shown at once and not recorded, so the
  // undo history stays the user's own moves. Finishes a gesture in progress.
  void place(const std::vector<BoneMove>& moves);
  // The selected bone to `to`, as one step; nothing when none is selected.
  void moveSelected(const Pose& to);
  void resetSelected();  // back to as segmented
  void resetAll();

  // A gesture (a drag, a stylus grab): begin from the bone's current pose,
  // update it any number of times without recording, then finish (one undo step
  // from where it began) or cancel (back to where it began). Beginning a gesture
  // finishes the one in progress; so do perform, undo, redo and loading.
  void beginMove(size_t bone);
  void updateMove(const Pose& pose);
  void finishMove();
  void cancelMove();
  std::optional<size_t> moving() const { return moving_; }

  // A locked bone cannot be selected, picked or moved by the user (a lesson's
  // fixed reference); locking the selected bone clears the selection. Scripts
  // (place) still move it.
  void setLocked(size_t bone, bool locked);
  bool locked(size_t bone) const;

  // Measurements are saved and loaded with the placements (not undo steps).
  void addMeasurement(const Measurement& measurement);
  void clearMeasurements();
  const std::vector<Measurement>& measurements() const { return measurements_; }
  Vec3 worldPoint(size_t bone, const Vec3& segmented) const { return pose(bone).apply(segmented); }
  double distance(const Measurement& m) const {
    return norm(worldPoint(m.to_bone, m.to_mm) - worldPoint(m.from_bone, m.from_mm));
  }

  bool undo();  // false when there is nothing to undo
  bool redo();
  const CommandHistory& history() const { return history_; }

  // Every bone by name, as placed now.
  std::vector<BonePlacement> placements() const;
  // Places the listed bones and puts the others back as segmented, as one undo
  // step. A name that is not one of the bones refuses the whole list with an
  // error naming `source` and the bone, and nothing changes.
  Status applyPlacements(const std::vector<BonePlacement>& placements, const std::string& source);
  // The placements and measurements (each with its distance as placed now), as a
  // scene file holds them.
  SceneFileContents sceneContents() const;
  // Places the bones (one undo step) and takes the measurements, as loaded: they
  // become the saved state. A bone that is not in the scene refuses the whole
  // contents with an error naming `source`, and nothing changes.
  Status applySceneContents(const SceneFileContents& contents, const std::string& source);
  // The poses and measurements as they are now have been saved.
  void markSaved();
  // Whether the poses (or the measurements) differ from those last saved or loaded
  // (at first: as segmented, none).
  // Undoing back to the saved poses makes them saved again.
  bool hasUnsavedMoves() const;

  void addObserver(EditorObserver& observer);
  void removeObserver(EditorObserver& observer);

 private:
  void apply(const PoseCommand& command);  // each move's `after`, no recording
  void notifyPoses(const std::vector<size_t>& bones);
  void notifyHistory();

  std::vector<EditedBone> bones_;
  std::vector<Pose> poses_;
  std::vector<Pose> saved_poses_;
  std::vector<bool> locked_;
  std::vector<Measurement> measurements_;
  bool measurements_saved_ = true;
  std::optional<size_t> selected_;
  CommandHistory history_;
  uint64_t poses_version_ = 1;
  std::optional<size_t> moving_;
  Pose move_start_;
  std::vector<EditorObserver*> observers_;
};

}  // namespace osteon::editing
