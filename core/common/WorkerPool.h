#pragma once
// Threads kept for short parallel loops run again and again (a proximity query
// every frame), where starting a thread per loop, as parallelFor does (≈ 50 µs
// on a 2-core virtual machine), is a large part of each.

#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <thread>
#include <type_traits>
#include <vector>

#include "common/Parallel.h"

namespace osteon {

class WorkerPool {
 public:
  // `threads` in all, the caller's included (0 = one per core): threads − 1 are kept, asleep between loops.
  explicit WorkerPool(unsigned threads = 0);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  // As parallelFor (common/Parallel.h): body(i) for every i in [begin, end), on
  // the kept threads and the caller's, handed out in order; the first exception
  // stops further indices and is rethrown. One loop at a time.
  template <class Body>
  void parallelFor(int64_t begin, int64_t end, Body&& body) {
    if (end <= begin) return;
    IndexDealer<std::remove_reference_t<Body>> dealer(begin, end, body);
    const std::function<void()> work = [&dealer] { dealer.run(); };
    if (workers_.empty() || end - begin == 1)
      work();
    else
      runEverywhere(work);
    dealer.rethrowFailure();
  }

 private:
  // Runs `work` on every kept thread and the caller's; returns when all are done.
  void runEverywhere(const std::function<void()>& work);
  void keep();

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  const std::function<void()>* work_ = nullptr;
  uint64_t round_ = 0;    // bumped by every runEverywhere
  unsigned running_ = 0;  // kept threads not yet done with this round
  bool stopping_ = false;
};

}  // namespace osteon
