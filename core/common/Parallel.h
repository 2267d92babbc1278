#pragma once
// A minimal parallel loop over an index range on std::thread workers.

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace osteon {

inline unsigned defaultThreadCount() { return std::max(1u, std::thread::hardware_concurrency()); }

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
  std::atomic<int64_t> next{begin};
  std::exception_ptr failure;
  std::mutex failure_mutex;
  auto worker = [&] {
    try {
      for (int64_t i; (i = next++) < end;) body(i);
    } catch (...) {
      next = end;
      std::lock_guard<std::mutex> lock(failure_mutex);
      if (!failure) failure = std::current_exception();
    }
  };
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < n; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
}

}  // namespace osteon
