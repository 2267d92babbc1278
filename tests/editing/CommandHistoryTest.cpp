#include <gtest/gtest.h>

#include "editing/CommandHistory.h"

namespace osteon::editing {
namespace {

Pose at(double x) { return {kIdentity3, {x, 0, 0}}; }

TEST(CommandHistory, UndoRevertsAndRedoReappliesStepsInOrder) {
  CommandHistory history;
  history.record({"", {{0, at(0), at(1)}}});
  history.record({"", {{1, at(0), at(2)}, {0, at(1), at(3)}}});
  EXPECT_EQ(history.undoCount(), 2u);

  auto last = history.undo();
  ASSERT_TRUE(last);
  ASSERT_EQ(last->moves().size(), 2u);  // both bones of the reset-like step at once
  EXPECT_EQ(last->moves()[1].before.translation_mm[0], 1);
  auto first = history.undo();
  ASSERT_TRUE(first);
  EXPECT_EQ(first->moves()[0].after.translation_mm[0], 1);
  EXPECT_FALSE(history.undo());

  auto again = history.redo();
  ASSERT_TRUE(again);
  EXPECT_EQ(again->moves()[0].after.translation_mm[0], 1);
  EXPECT_EQ(history.redoCount(), 1u);
}

TEST(CommandHistory, ANewStepForgetsWhatCouldBeRedone) {
  CommandHistory history;
  history.record({"", {{0, at(0), at(1)}}});
  ASSERT_TRUE(history.undo());
  history.record({"", {{0, at(0), at(5)}}});
  EXPECT_FALSE(history.redo());
  EXPECT_EQ(history.undoCount(), 1u);
}

TEST(CommandHistory, StepsThatMoveNothingAreNotRecorded) {
  CommandHistory history;
  history.record({"", {{0, at(2), at(2)}}});
  history.record({"", {}});
  EXPECT_EQ(history.undoCount(), 0u);
  history.record({"", {{0, at(2), at(2)}, {1, at(0), at(1)}}});
  auto step = history.undo();
  ASSERT_TRUE(step);
  EXPECT_EQ(step->moves().size(), 1u);  // only the bone that moved
}

}  // namespace
}  // namespace osteon::editing
