#pragma once
// Undo and redo of bone moves. One step is one user action: a whole drag, a
// nudge, a reset (of one bone or of all), or loading a scene file.

#include <cstddef>
#include <optional>
#include <vector>

#include "common/Pose.h"

namespace osteon::viewer {

struct BoneMove {
  size_t bone = 0;
  Pose before, after;
};
using PoseStep = std::vector<BoneMove>;

class PoseHistory {
 public:
  // Records a step that has already been applied; forgets what could be redone.
  // Steps that move nothing are not recorded.
  void record(PoseStep step);
  // The step to revert (apply each move's `before`), or nothing when at the start.
  std::optional<PoseStep> undo();
  // The step to apply again (each move's `after`), or nothing when at the end.
  std::optional<PoseStep> redo();
  size_t undoCount() const { return done_.size(); }
  size_t redoCount() const { return undone_.size(); }

 private:
  std::vector<PoseStep> done_, undone_;
};

bool samePose(const Pose& a, const Pose& b);

}  // namespace osteon::viewer
