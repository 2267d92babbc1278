#include "common/WorkerPool.h"

#include <algorithm>

#include "common/Parallel.h"

namespace osteon {

WorkerPool::WorkerPool(unsigned threads) {
  const unsigned n = threads == 0 ? defaultThreadCount() : threads;
  for (unsigned t = 1; t < n; ++t) workers_.emplace_back([this] { keep(); });
}

WorkerPool::~WorkerPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  for (std::thread& t : workers_) t.join();
}

void WorkerPool::keep() {
  uint64_t seen = 0;
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    wake_.wait(lock, [&] { return stopping_ || round_ != seen; });
    if (stopping_) return;
    seen = round_;
    const std::function<void()>* work = work_;
    lock.unlock();
    (*work)();
    lock.lock();
    if (--running_ == 0) done_.notify_one();
  }
}

void WorkerPool::runEverywhere(const std::function<void()>& work) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    work_ = &work;
    running_ = static_cast<unsigned>(workers_.size());
    ++round_;
  }
  wake_.notify_all();
  work();
  std::unique_lock<std::mutex> lock(mutex_);
  done_.wait(lock, [&] { return running_ == 0; });
}

}  // namespace osteon
