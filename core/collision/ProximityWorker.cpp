#include "collision/ProximityWorker.h"

#include <chrono>

namespace osteon::collision {

ProximityWorker::ProximityWorker(std::unique_ptr<ProximityEngine> engine)
    : engine_(std::move(engine)), thread_([this] { run(); }) {}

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
  changed_.wait(lock, [&] { return stop_ || (latest_ && latest_->generation >= generation); });
  return latest_;
}

void ProximityWorker::run() {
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
