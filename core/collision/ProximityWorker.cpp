#include "collision/ProximityWorker.h"

#include <chrono>

namespace osteon::collision {

ProximityWorker::ProximityWorker(std::unique_ptr<ProximityEngine> engine)
    : engine_(std::move(engine)), built_seconds_(0.0), thread_([this] { run(); }) {}

ProximityWorker::ProximityWorker(EngineFactory make_engine)
    : make_engine_(std::move(make_engine)), thread_([this] { run(); }) {}

std::optional<double> ProximityWorker::builtSeconds() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return built_seconds_;
}

std::optional<Error> ProximityWorker::failure() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return failure_;
}

ProximityWorker::~ProximityWorker() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  changed_.notify_all();
  thread_.join();
}

uint64_t ProximityWorker::submit(std::vector<Pose> poses) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    pending_ = std::move(poses);
    pending_generation_ = ++submitted_;
  }
  changed_.notify_all();
  return submitted_;
}

std::shared_ptr<const TimedReport> ProximityWorker::latest() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return latest_;
}

std::shared_ptr<const TimedReport> ProximityWorker::waitFor(uint64_t generation) const {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [&] { return stop_ || failure_ || (latest_ && latest_->generation >= generation); });
  return latest_;
}

void ProximityWorker::run() {
  if (make_engine_) {
    const auto start = std::chrono::steady_clock::now();
    auto made = make_engine_();
    std::lock_guard<std::mutex> lock(mutex_);
    if (made) {
      engine_ = std::move(*made);
      built_seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    } else {
      failure_ = made.error();
    }
  }
  changed_.notify_all();
  if (!engine_) return;
  for (;;) {
    std::vector<Pose> poses;
    uint64_t generation = 0;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      changed_.wait(lock, [&] { return stop_ || pending_generation_ != 0; });
      if (stop_) return;
      poses = std::move(pending_);
      generation = pending_generation_;
      pending_generation_ = 0;
    }
    const auto start = std::chrono::steady_clock::now();
    for (size_t b = 0; b < poses.size() && b < engine_->boneCount(); ++b) engine_->setPose(b, poses[b]);
    auto done = std::make_shared<TimedReport>();
    done->report = engine_->query();
    done->generation = generation;
    done->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    {
      std::lock_guard<std::mutex> lock(mutex_);
      latest_ = std::move(done);
    }
    changed_.notify_all();
  }
}

}  // namespace osteon::collision
