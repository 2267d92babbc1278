#include "BackgroundMesher.h"

namespace osteon::studio_app {

BackgroundMesher::BackgroundMesher(const VolumeGeometry& geometry, mesh::BoneMeshParams params)
    : pending_{LabelImage(geometry, 0), {}}, meshed_{LabelImage(geometry, 0), {}}, params_(std::move(params)) {}

BackgroundMesher::~BackgroundMesher() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
    has_pending_ = false;
  }
  wake_.notify_all();
  if (worker_.joinable()) worker_.join();
}

void BackgroundMesher::request(const LabelledVolume& labels) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    pending_ = labels;  // into the memory of an earlier request's copy
    has_pending_ = true;
    if (!worker_.joinable()) worker_ = std::thread([this] { run(); });
  }
  wake_.notify_all();
}

std::optional<Expected<std::vector<TriangleMesh>>> BackgroundMesher::take() {
  std::lock_guard<std::mutex> lock(mutex_);
  auto made = std::move(made_);
  made_.reset();
  return made;
}

bool BackgroundMesher::busy() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return meshing_ || has_pending_;
}

void BackgroundMesher::run() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (true) {
    wake_.wait(lock, [this] { return stop_ || has_pending_; });
    if (stop_) return;
    std::swap(pending_, meshed_);
    has_pending_ = false;
    meshing_ = true;
    lock.unlock();
    Expected<std::vector<TriangleMesh>> made = std::vector<TriangleMesh>();
    const LabelledVolume& labels = meshed_;
    if (!labels.table.labels.empty()) {
      try {
        auto meshes = mesh::meshBones(labels, params_);
        made = meshes ? Expected<std::vector<TriangleMesh>>(std::move(meshes->meshes))
                      : Expected<std::vector<TriangleMesh>>(meshes.error());
      } catch (const std::exception& e) {  // out of memory: the window goes on without new meshes
        made = internalError(std::string("meshing the bones: ") + e.what());
      }
    }
    lock.lock();
    meshing_ = false;
    made_ = std::move(made);
  }
}

}  // namespace osteon::studio_app
