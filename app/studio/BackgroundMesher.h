#pragma once
// The 3D view's bone meshes, made off the window's thread: each request copies
// the labels and meshes every bone on a worker (as `osteon mesh` does, with the
// parameters given), so a paint stroke or a segmentation never stalls a frame.
// Requests that come while one is being meshed fold into the newest; take()
// hands over the newest meshes made.

#include <condition_variable>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "common/Expected.h"
#include "common/LabelTable.h"
#include "common/TriangleMesh.h"
#include "mesh/BoneMeshing.h"

namespace osteon::studio_app {

class BackgroundMesher {
 public:
  // The labels' grid: room for two copies of them is made (and touched) at once,
  // so that no request pays for fresh memory while the window draws.
  explicit BackgroundMesher(const VolumeGeometry& geometry, mesh::BoneMeshParams params = {});
  BackgroundMesher(const BackgroundMesher&) = delete;
  BackgroundMesher& operator=(const BackgroundMesher&) = delete;
  ~BackgroundMesher();  // waits for the meshing under way, drops what is pending

  void request(const LabelledVolume& labels);
  // The meshes of the newest request done since the last take (in label order;
  // none for labels without bones), or its error; nothing while none is new.
  std::optional<Expected<std::vector<TriangleMesh>>> take();
  // Whether a request is being meshed or waits.
  bool busy() const;

 private:
  void run();

  mutable std::mutex mutex_;
  std::condition_variable wake_;
  // The labels asked for, and those being meshed: swapped, never freed, so that a
  // copy reuses their memory (a copy into fresh memory is mostly page faults:
  // about 0.1 s for the default phantom's labels).
  LabelledVolume pending_, meshed_;
  mesh::BoneMeshParams params_;
  bool has_pending_ = false;
  std::optional<Expected<std::vector<TriangleMesh>>> made_;
  bool meshing_ = false, stop_ = false;
  std::thread worker_;  // started by the first request
};

}  // namespace osteon::studio_app
