// The only translation unit of the segmentation module that includes ITK.
#include "segmentation/Smoothing.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <mutex>

#include <itkCurvatureFlowImageFilter.h>
#include <itkImage.h>
#include <itkMinMaxCurvatureFlowImageFilter.h>

#include "common/Parallel.h"

namespace osteon::segmentation {
namespace {

template <unsigned Dim>
using FloatImage = itk::Image<float, Dim>;

// Copies `count` int16 values starting at `first` into a new float image of `size`.
template <unsigned Dim>
typename FloatImage<Dim>::Pointer toFloatImage(const int16_t* first, const std::array<int64_t, Dim>& size,
                                                const double* spacing) {
  auto image = FloatImage<Dim>::New();
  typename FloatImage<Dim>::SizeType itk_size;
  typename FloatImage<Dim>::SpacingType itk_spacing;
  for (unsigned d = 0; d < Dim; ++d) {
    itk_size[d] = static_cast<itk::SizeValueType>(size[d]);
    itk_spacing[d] = spacing[d];
  }
  image->SetRegions(typename FloatImage<Dim>::RegionType(itk_size));
  image->SetSpacing(itk_spacing);
  image->Allocate();
  float* out = image->GetBufferPointer();
  const size_t count = image->GetPixelContainer()->Size();
  for (size_t i = 0; i < count; ++i) out[i] = first[i];
  return image;
}

void toHu(const float* in, size_t count, int16_t* out) {
  for (size_t i = 0; i < count; ++i)
    out[i] = static_cast<int16_t>(std::clamp(std::lround(in[i]), -32768L, 32767L));
}

// ITK takes the derivatives in mm, so the time step is in mm² and a step fine on
// a 1 mm grid diverges on a finer one: the knee's 0.35 mm pixels once tripled the
// noise instead of smoothing it. Capped at half the grid's stability limit
// (0.25 h² per slice, 0.125 h² in 3D, h the finest spacing).
template <unsigned Dim>
double stableTimeStep(const SmoothingParams& p, const double* spacing) {
  double finest = spacing[0];
  for (unsigned d = 1; d < Dim; ++d) finest = std::min(finest, spacing[d]);
  const double limit = (Dim == 2 ? 0.25 : 0.125) * finest * finest;
  return std::min(p.time_step, 0.5 * limit);
}

template <unsigned Dim>
typename FloatImage<Dim>::Pointer runFilter(typename FloatImage<Dim>::Pointer input, const SmoothingParams& p,
                                            unsigned work_units) {
  const double time_step = stableTimeStep<Dim>(p, input->GetSpacing().GetDataPointer());
  typename FloatImage<Dim>::Pointer output;
  if (p.filter == SmoothingFilter::MinMaxCurvatureFlow) {
    using Filter = itk::MinMaxCurvatureFlowImageFilter<FloatImage<Dim>, FloatImage<Dim>>;
    auto filter = Filter::New();
    filter->SetInput(input);
    filter->SetNumberOfIterations(static_cast<unsigned>(p.iterations));
    filter->SetTimeStep(time_step);
    filter->SetStencilRadius(p.min_max_radius);
    if (work_units) filter->SetNumberOfWorkUnits(work_units);
    filter->Update();
    output = filter->GetOutput();
  } else {
    using Filter = itk::CurvatureFlowImageFilter<FloatImage<Dim>, FloatImage<Dim>>;
    auto filter = Filter::New();
    filter->SetInput(input);
    filter->SetNumberOfIterations(static_cast<unsigned>(p.iterations));
    filter->SetTimeStep(time_step);
    if (work_units) filter->SetNumberOfWorkUnits(work_units);
    filter->Update();
    output = filter->GetOutput();
  }
  return output;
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
      auto image = toFloatImage<3>(ct.voxels.data(), {size[0], size[1], size[2]}, spacing);
      auto smoothed = runFilter<3>(image, params, 0);
      toHu(smoothed->GetBufferPointer(), out.voxels.size(), out.voxels.data());
      report(progress, "smoothing", 1.0);
      return out;
    }
    const int64_t slice_pixels = size[0] * size[1];
    std::atomic<int64_t> done{0};
    std::mutex failure_mutex;
    std::string failure;
    parallelFor(0, size[2], [&](int64_t k) {
      try {
        auto image = toFloatImage<2>(ct.voxels.data() + k * slice_pixels, {size[0], size[1]}, spacing);
        auto smoothed = runFilter<2>(image, params, 1);
        toHu(smoothed->GetBufferPointer(), static_cast<size_t>(slice_pixels), out.voxels.data() + k * slice_pixels);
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
