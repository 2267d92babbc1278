#pragma once
// One user action on the bones' poses, as a command that can be undone: the
// moves of one or more bones, each from a pose to a pose. Its inverse swaps
// them, as osgManipulator::Command's inverse does. A whole drag, a nudge, a
// reset (of one bone or of all) and loading placements are one command each.

#include <cstddef>
#include <string>
#include <vector>

#include "common/Pose.h"

namespace osteon::editing {

struct BoneMove {
  size_t bone = 0;  // an index into the editor's bones
  Pose before, after;
};

class PoseCommand {
 public:
  PoseCommand() = default;
  // `label` says what the user did ("move femur", "reset all"); it may be empty.
  PoseCommand(std::string label, std::vector<BoneMove> moves);

  const std::string& label() const { return label_; }
  const std::vector<BoneMove>& moves() const { return moves_; }
  // Each move from `after` back to `before`, in the same order.
  PoseCommand inverse() const;
  // The same command without the moves that end where they began.
  PoseCommand withoutStills() const;
  bool empty() const { return moves_.empty(); }

 private:
  std::string label_;
  std::vector<BoneMove> moves_;
};

// Exactly equal (no tolerance): a move that changes a pose at all is recorded.
bool samePose(const Pose& a, const Pose& b);

}  // namespace osteon::editing
