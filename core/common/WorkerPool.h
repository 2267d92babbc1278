#pragma once
// Threads kept for short parallel loops run again and again (a proximity query
// every frame), where starting a thread per loop, as parallelFor does (≈ 50 µs
// on a 2-core virtual machine), is a large part of each.

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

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
    std::atomic<int64_t> next{begin};
    std::exception_ptr failure;
    std::mutex failure_mutex;
    const std::function<void()> work = [&] {
      try {
        for (int64_t i; (i = next++) < end;) body(i);
      } catch (...) {
        next = end;
        std::lock_guard<std::mutex> lock(failure_mutex);
        if (!failure) failure = std::current_exception();
      }
    };
    if (workers_.empty() || end - begin == 1)
      work();
    else
      runEverywhere(work);
    if (failure) std::rethrow_exception(failure);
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
