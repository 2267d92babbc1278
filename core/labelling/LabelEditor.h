#pragma once
// The label editing model of the studio, without OpenSceneGraph: paint and erase
// with a brush, give a connected piece to another bone, merge two bones, split a
// bone by a cut drawn on a slice, add a bone. Every edit is one undo step that
// stores only the voxels it changed (VoxelChange) and, when it changes the bone
// list, the list before and after. Steps are named as the history panel shows
// them: "paint femur, 1,240 voxels".
//
// Positions are LPS mm; a bone is named as in the label table. Errors name the
// bone or the position at fault and change nothing. Not thread-safe: one thread
// (the studio's) drives an editor.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "common/Expected.h"
#include "common/LabelTable.h"
#include "common/Text.h"
#include "labelling/Brush.h"
#include "labelling/VoxelChange.h"

namespace osteon::labelling {

// What an edit did, as its undo step is named.
struct EditSummary {
  std::string name;    // e.g. "paint femur, 1,240 voxels"
  int64_t voxels = 0;  // changed; 0: nothing changed and no step was recorded
};

class LabelEditor {
 public:
  explicit LabelEditor(LabelledVolume labels);

  const LabelledVolume& labels() const { return labels_; }
  // Grows with every change of the voxels or the bone list (undo and redo too).
  uint64_t version() const { return version_; }

  // A new bone with the lowest free label value; refused when the name is empty
  // or taken, or all 255 values are used. Without a colour it gets the palette's.
  Expected<EditSummary> addBone(const std::string& name, std::optional<Rgb> colour = std::nullopt);
  // Every voxel under the brush becomes `bone`, whatever it was.
  // Only voxels the mask holds, when it has a test.
  Expected<EditSummary> paint(const BrushStroke& stroke, const std::string& bone, const VoxelMask& mask = {});
  // Every voxel under the brush that is `only_bone` (any bone when empty) becomes background.
  Expected<EditSummary> erase(const BrushStroke& stroke, const std::string& only_bone = "");
  // The face-connected piece of one label under `at_lps_mm` goes to `bone`;
  // refused on background.
  Expected<EditSummary> assignPiece(const Vec3& at_lps_mm, const std::string& bone);
  // Every voxel of `from` goes to `into`, and `from` leaves the bone list.
  Expected<EditSummary> merge(const std::string& from, const std::string& into);
  // Cuts `bone` along the segment from `cut_from` to `cut_to` (drawn on a slice
  // across `slice_axis`, and extruded through every slice). The cut's voxels stay
  // with `bone`, as does the largest face-connected piece of the rest; every other
  // piece becomes the new bone `new_bone`. Refused when the cut does not separate
  // the bone, or the segment is shorter than a voxel.
  Expected<EditSummary> split(const std::string& bone, const Vec3& cut_from, const Vec3& cut_to, int slice_axis,
                              const std::string& new_bone);
  // `bone` grown by margin_mm (> 0) into the background around it, or shrunk by
  // −margin_mm (< 0): its voxels within that distance of a voxel not its own go
  // to the background. Distances between voxel centres in mm, as 3D Slicer's
  // Margin effect.
  Expected<EditSummary> margin(const std::string& bone, double margin_mm);
  // `bone` becomes the voxels set in `inside` (one per voxel of the volume, as a
  // regrowing of it gives them), where no other bone is: its voxels outside go to
  // the background, the background inside comes to it, other bones keep theirs.
  // `what` names the step ("threshold femur at 400 HU").
  Expected<EditSummary> replaceBone(const std::string& bone, const std::vector<uint8_t>& inside,
                                    const std::string& what);

  // The whole volume replaced (a segmentation's result), as one step named
  // `what` ("segment: 4 bones"); its grid must be this volume's.
  Expected<EditSummary> replaceAll(LabelledVolume labels, const std::string& what);

  bool undo();  // false when there is nothing to undo
  bool redo();
  size_t undoCount() const { return done_.size(); }
  size_t redoCount() const { return undone_.size(); }
  // The steps that undo would revert, oldest first.
  std::vector<std::string> historyNames() const;
  std::optional<std::string> nextUndo() const;
  std::optional<std::string> nextRedo() const;
  void forgetRedo();            // a step elsewhere (the seeds) comes after this history's undone steps
  size_t historyBytes() const;  // memory the undo and redo steps hold

 private:
  struct Step {
    std::string name;
    std::vector<VoxelChange> changes;  // applied in order, reverted in reverse
    std::optional<LabelTable> table_before, table_after;
    int64_t voxels() const;
    size_t bytes() const;
  };

  Expected<const LabelInfo*> bone(const std::string& name) const;
  std::string describe(const std::string& what, int64_t voxels) const;
  EditSummary record(Step step);  // applies nothing: the step is already in the volume
  void apply(const Step& step);
  void revert(const Step& step);

  LabelledVolume labels_;
  std::vector<Step> done_, undone_;
  uint64_t version_ = 1;
};

}  // namespace osteon::labelling
