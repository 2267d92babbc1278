#pragma once
// Proximity queries off the render thread: the viewer hands in the newest poses
// and always reads the newest finished report, never waiting for one. Its engine
// runs on the worker's own thread only; submit, latest and waitFor may be called
// from any thread.

#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "collision/ProximityEngine.h"

namespace osteon::collision {

struct TimedReport {
  ProximityReport report;
  uint64_t generation = 0;  // of the poses it was computed for
  double seconds = 0;       // how long the query took
};

class ProximityWorker {
 public:
  using EngineFactory = std::function<Expected<std::unique_ptr<ProximityEngine>>()>;

  explicit ProximityWorker(std::unique_ptr<ProximityEngine> engine);
  // Builds the engine on the worker's own thread first (31 bones' hierarchies
  // take about a second: a window need not wait for them). Poses submitted
  // meanwhile are queried once it is built; if building fails, failure() says why
  // and no report comes.
  explicit ProximityWorker(EngineFactory make_engine);
  ~ProximityWorker();  // stops and joins the thread
  ProximityWorker(const ProximityWorker&) = delete;
  ProximityWorker& operator=(const ProximityWorker&) = delete;

  // Queues the poses (one per bone, as many as the engine's bones; LPS mm) and
  // returns their generation, from 1 on; poses queued
  // before and not yet started are dropped.
  uint64_t submit(std::vector<Pose> poses);
  // The newest finished report; null before the first.
  std::shared_ptr<const TimedReport> latest() const;
  // Blocks until a report for `generation` or later is done (for tests and
  // headless runs).
  std::shared_ptr<const TimedReport> waitFor(uint64_t generation) const;
  // Once the engine is there: how long building it took (0 when it was given).
  std::optional<double> builtSeconds() const;
  std::optional<Error> failure() const;

 private:
  void run();

  EngineFactory make_engine_;
  std::unique_ptr<ProximityEngine> engine_;
  std::optional<double> built_seconds_;
  std::optional<Error> failure_;
  mutable std::mutex mutex_;
  mutable std::condition_variable changed_;
  std::vector<Pose> pending_;
  uint64_t pending_generation_ = 0, submitted_ = 0;
  bool stop_ = false;
  std::shared_ptr<const TimedReport> latest_;
  std::thread thread_;
};

}  // namespace osteon::collision
