// parallelFor: every index once, and a throwing body stops the loop cleanly.
#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "common/Parallel.h"
#include "common/Progress.h"

namespace osteon {
namespace {

TEST(ParallelFor, CallsTheBodyOnceForEveryIndex) {
  std::vector<std::atomic<int>> calls(1000);
  parallelFor(
      0, 1000, [&](int64_t i) { ++calls[static_cast<size_t>(i)]; }, 4);
  for (const auto& c : calls) EXPECT_EQ(c.load(), 1);
}

TEST(ParallelFor, AThrowingBodyStopsTheLoopJoinsEveryWorkerAndRethrowsTheFirstError) {
  std::atomic<int> started{0};
  try {
    parallelFor(
        0, 100000,
        [&](int64_t i) {
          ++started;
          if (i == 10) throw std::runtime_error("index 10");
          // Slow enough that the other workers cannot run through every index while
          // the exception unwinds (slow under the sanitizers).
          std::this_thread::sleep_for(std::chrono::microseconds(50));
        },
        4);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "index 10");
  }
  // Workers stop taking indices once one failed: far fewer than all ran.
  EXPECT_LT(started.load(), 100000);
  // And a cancelled progress report comes through as itself.
  EXPECT_THROW(parallelFor(
                   0, 64, [](int64_t) { throw Cancelled(); }, 2),
               Cancelled);
}

}  // namespace
}  // namespace osteon
