#pragma once
// A minimal parallel loop over an index range on std::thread workers.

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <exception>
#include <mutex>
#include <thread>
#include <type_traits>
#include <vector>

namespace osteon {

inline unsigned defaultThreadCount() { return std::max(1u, std::thread::hardware_concurrency()); }

// Hands out the indices [begin, end) one at a time to every thread that calls
// run(), calling body(i) for each; when body throws, no further index is handed
// out and the first exception is kept for rethrowFailure().
template <class Body>
class IndexDealer {
 public:
  IndexDealer(int64_t begin, int64_t end, Body& body) : next_(begin), end_(end), body_(body) {}

  void run() {
    try {
      for (int64_t i; (i = next_++) < end_;) body_(i);
    } catch (...) {
      next_ = end_;
      std::lock_guard<std::mutex> lock(failure_mutex_);
      if (!failure_) failure_ = std::current_exception();
    }
  }
  void rethrowFailure() const {
    if (failure_) std::rethrow_exception(failure_);
  }

 private:
  std::atomic<int64_t> next_;
  const int64_t end_;
  Body& body_;
  std::mutex failure_mutex_;
  std::exception_ptr failure_;
};

// Calls body(i) for every i in [begin, end), in chunks handed out dynamically to
// `threads` workers (0 = one per core). body must be safe to call concurrently
// for different i; results must not depend on which thread runs which i. When
// body throws (a cancelled progress report, an allocation failure), no further
// chunk starts, every worker is joined, and the first exception is rethrown.
template <class Body>
void parallelFor(int64_t begin, int64_t end, Body&& body, unsigned threads = 0) {
  if (end <= begin) return;
  const unsigned n = std::min<int64_t>(threads == 0 ? defaultThreadCount() : threads, end - begin);
  if (n <= 1) {
    for (int64_t i = begin; i < end; ++i) body(i);
    return;
  }
  IndexDealer<std::remove_reference_t<Body>> dealer(begin, end, body);
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < n; ++t) pool.emplace_back([&dealer] { dealer.run(); });
  dealer.run();
  for (std::thread& t : pool) t.join();
  dealer.rethrowFailure();
}

}  // namespace osteon
