// WorkerPool: every index once in every loop, on threads kept between loops, and
// a throwing body stops the loop and leaves the pool usable.
#include <atomic>
#include <chrono>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "common/WorkerPool.h"

namespace osteon {
namespace {

TEST(WorkerPool, EachLoopCallsTheBodyOnceForEveryIndexOnTheSameKeptThreads) {
  WorkerPool pool(3);
  std::mutex mutex;
  std::set<std::thread::id> threads;
  for (int loop = 0; loop < 200; ++loop) {
    std::vector<std::atomic<int>> calls(257);
    pool.parallelFor(0, 257, [&](int64_t i) {
      ++calls[static_cast<size_t>(i)];
      std::lock_guard<std::mutex> lock(mutex);
      threads.insert(std::this_thread::get_id());
    });
    for (const auto& c : calls) ASSERT_EQ(c.load(), 1) << "loop " << loop;
  }
  // The caller's thread and at most the two kept ones, whatever the number of loops.
  EXPECT_LE(threads.size(), 3u);
}

TEST(WorkerPool, AThrowingBodyStopsTheLoopRethrowsAndThePoolRunsTheNextLoop) {
  WorkerPool pool(2);
  std::atomic<int> started{0};
  EXPECT_THROW(pool.parallelFor(0, 100000,
                                [&](int64_t i) {
                                  ++started;
                                  if (i == 5) throw std::runtime_error("index 5");
                                  std::this_thread::sleep_for(std::chrono::microseconds(50));
                                }),
               std::runtime_error);
  EXPECT_LT(started.load(), 100000);
  std::atomic<int64_t> sum{0};
  pool.parallelFor(0, 100, [&](int64_t i) { sum += i; });
  EXPECT_EQ(sum.load(), 4950);
}

}  // namespace
}  // namespace osteon
