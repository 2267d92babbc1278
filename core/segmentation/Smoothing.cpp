// The smoothing around ITK's filters (detail/ItkCurvatureFlow.cpp): int16 HU to
// float and back, the stable time step, one slice per work item.
#include "segmentation/Smoothing.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <mutex>
#include <vector>

#include "common/Parallel.h"
#include "detail/ItkCurvatureFlow.h"

namespace osteon::segmentation {
namespace {

void toHu(const float* in, size_t count, int16_t* out) {
  for (size_t i = 0; i < count; ++i) out[i] = static_cast<int16_t>(std::clamp(std::lround(in[i]), -32768L, 32767L));
}

// ITK takes the derivatives in mm, so the time step is in mm² and a step fine on
// a 1 mm grid diverges on a finer one: the knee's 0.35 mm pixels once tripled the
// noise instead of smoothing it. Capped at half the grid's stability limit
// (0.25 h² per slice, 0.125 h² in 3D, h the finest spacing).
double stableTimeStep(const SmoothingParams& p, const double* spacing, unsigned dims) {
  double finest = spacing[0];
  for (unsigned d = 1; d < dims; ++d) finest = std::min(finest, spacing[d]);
  const double limit = (dims == 2 ? 0.25 : 0.125) * finest * finest;
  return std::min(p.time_step, 0.5 * limit);
}

// Smooths one block of voxels from `in` into `out` (dims 2: a slice; 3: the volume).
void smoothBlock(const int16_t* in, int16_t* out, unsigned dims, const int64_t* size, const double* spacing,
                 const SmoothingParams& p, unsigned work_units) {
  size_t count = 1;
  for (unsigned d = 0; d < dims; ++d) count *= static_cast<size_t>(size[d]);
  const std::vector<float> input(in, in + count);
  std::vector<float> smoothed(count);
  detail::runItkCurvatureFlow(input.data(), smoothed.data(), dims, size, spacing, p, stableTimeStep(p, spacing, dims),
                              work_units);
  toHu(smoothed.data(), count, out);
}

}  // namespace

Expected<CtVolume> smoothCt(const CtVolume& ct, const SmoothingParams& params, const ProgressFn& progress) {
  CtVolume out(ct.geometry);
  if (params.mode == SmoothingMode::None || params.iterations == 0) {
    out.voxels = ct.voxels;
    return out;
  }
  const Index3 size = ct.geometry.size;
  const double* spacing = ct.geometry.spacing_mm.data();
  try {
    if (params.mode == SmoothingMode::Volume) {
      report(progress, "smoothing", 0.0);
      smoothBlock(ct.voxels.data(), out.voxels.data(), 3, size.data(), spacing, params, 0);
      report(progress, "smoothing", 1.0);
      return out;
    }
    const int64_t slice_pixels = size[0] * size[1];
    std::atomic<int64_t> done{0};
    std::mutex failure_mutex;
    std::string failure;
    parallelFor(0, size[2], [&](int64_t k) {
      try {
        smoothBlock(ct.voxels.data() + k * slice_pixels, out.voxels.data() + k * slice_pixels, 2, size.data(), spacing,
                    params, 1);
      } catch (const std::exception& e) {
        std::lock_guard<std::mutex> lock(failure_mutex);
        failure = e.what();
      }
      const int64_t finished = ++done;
      if (finished % 8 == 0 || finished == size[2]) {
        std::lock_guard<std::mutex> lock(failure_mutex);
        report(progress, "smoothing", static_cast<double>(finished) / static_cast<double>(size[2]));
      }
    });
    if (!failure.empty()) return internalError("curvature-flow smoothing failed: " + failure);
  } catch (const std::exception& e) {
    return internalError(std::string("curvature-flow smoothing failed: ") + e.what());
  }
  return out;
}

}  // namespace osteon::segmentation
