#include "PoseHistory.h"

#include <algorithm>

namespace osteon::viewer {

bool samePose(const Pose& a, const Pose& b) { return a.rotation == b.rotation && a.translation_mm == b.translation_mm; }

void PoseHistory::record(PoseStep step) {
  step.erase(std::remove_if(step.begin(), step.end(), [](const BoneMove& m) { return samePose(m.before, m.after); }),
             step.end());
  if (step.empty()) return;
  done_.push_back(std::move(step));
  undone_.clear();
}

std::optional<PoseStep> PoseHistory::undo() {
  if (done_.empty()) return std::nullopt;
  undone_.push_back(std::move(done_.back()));
  done_.pop_back();
  return undone_.back();
}

std::optional<PoseStep> PoseHistory::redo() {
  if (undone_.empty()) return std::nullopt;
  done_.push_back(std::move(undone_.back()));
  undone_.pop_back();
  return done_.back();
}

}  // namespace osteon::viewer
