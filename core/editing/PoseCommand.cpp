#include "editing/PoseCommand.h"

#include <algorithm>

namespace osteon::editing {

bool samePose(const Pose& a, const Pose& b) { return a.rotation == b.rotation && a.translation_mm == b.translation_mm; }

PoseCommand::PoseCommand(std::string label, std::vector<BoneMove> moves)
    : label_(std::move(label)), moves_(std::move(moves)) {}

PoseCommand PoseCommand::inverse() const {
  std::vector<BoneMove> moves = moves_;
  for (BoneMove& m : moves) std::swap(m.before, m.after);
  return {label_, std::move(moves)};
}

PoseCommand PoseCommand::withoutStills() const {
  std::vector<BoneMove> moves = moves_;
  moves.erase(std::remove_if(moves.begin(), moves.end(), [](const BoneMove& m) { return samePose(m.before, m.after); }),
              moves.end());
  return {label_, std::move(moves)};
}

}  // namespace osteon::editing
