#pragma once
// Undo and redo of pose commands, in order. Not thread-safe: one editor owns it.

#include <cstddef>
#include <optional>
#include <vector>

#include "editing/PoseCommand.h"

namespace osteon::editing {

class CommandHistory {
 public:
  // Records a command that has already been applied, without its still moves,
  // and forgets what could be redone. A command that moves nothing is not recorded.
  void record(const PoseCommand& command);
  // The command to revert (apply its inverse), or nothing when at the start.
  std::optional<PoseCommand> undo();
  // The command to apply again, or nothing when at the end.
  std::optional<PoseCommand> redo();
  size_t undoCount() const { return done_.size(); }
  size_t redoCount() const { return undone_.size(); }

 private:
  std::vector<PoseCommand> done_, undone_;
};

}  // namespace osteon::editing
