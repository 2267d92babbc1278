#include "editing/CommandHistory.h"

namespace osteon::editing {

void CommandHistory::record(const PoseCommand& command) {
  PoseCommand moving = command.withoutStills();
  if (moving.empty()) return;
  done_.push_back(std::move(moving));
  undone_.clear();
}

std::optional<PoseCommand> CommandHistory::undo() {
  if (done_.empty()) return std::nullopt;
  undone_.push_back(std::move(done_.back()));
  done_.pop_back();
  return undone_.back();
}

std::optional<PoseCommand> CommandHistory::redo() {
  if (undone_.empty()) return std::nullopt;
  done_.push_back(std::move(undone_.back()));
  undone_.pop_back();
  return done_.back();
}

}  // namespace osteon::editing
