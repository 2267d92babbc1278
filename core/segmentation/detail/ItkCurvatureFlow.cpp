#include "detail/ItkCurvatureFlow.h"

#include <algorithm>
#include <type_traits>

#include <itkCurvatureFlowImageFilter.h>
#include <itkImage.h>
#include <itkMinMaxCurvatureFlowImageFilter.h>

namespace osteon::segmentation::detail {
namespace {

template <unsigned Dim>
using FloatImage = itk::Image<float, Dim>;

template <unsigned Dim>
typename FloatImage<Dim>::Pointer imageOf(const float* in, const int64_t* size, const double* spacing_mm) {
  auto image = FloatImage<Dim>::New();
  typename FloatImage<Dim>::SizeType itk_size;
  typename FloatImage<Dim>::SpacingType itk_spacing;
  for (unsigned d = 0; d < Dim; ++d) {
    itk_size[d] = static_cast<itk::SizeValueType>(size[d]);
    itk_spacing[d] = spacing_mm[d];
  }
  image->SetRegions(typename FloatImage<Dim>::RegionType(itk_size));
  image->SetSpacing(itk_spacing);
  image->Allocate();
  std::copy(in, in + image->GetPixelContainer()->Size(), image->GetBufferPointer());
  return image;
}

template <typename Filter, unsigned Dim>
typename FloatImage<Dim>::Pointer run(typename FloatImage<Dim>::Pointer input, const SmoothingParams& p,
                                      double time_step, unsigned work_units) {
  auto filter = Filter::New();
  filter->SetInput(input);
  filter->SetNumberOfIterations(static_cast<unsigned>(p.iterations));
  filter->SetTimeStep(time_step);
  if constexpr (std::is_same_v<Filter, itk::MinMaxCurvatureFlowImageFilter<FloatImage<Dim>, FloatImage<Dim>>>)
    filter->SetStencilRadius(p.min_max_radius);
  if (work_units) filter->SetNumberOfWorkUnits(work_units);
  filter->Update();
  return filter->GetOutput();
}

template <unsigned Dim>
void smooth(const float* in, float* out, const int64_t* size, const double* spacing_mm, const SmoothingParams& p,
            double time_step, unsigned work_units) {
  auto input = imageOf<Dim>(in, size, spacing_mm);
  typename FloatImage<Dim>::Pointer output;
  if (p.filter == SmoothingFilter::MinMaxCurvatureFlow)
    output = run<itk::MinMaxCurvatureFlowImageFilter<FloatImage<Dim>, FloatImage<Dim>>, Dim>(input, p, time_step,
                                                                                             work_units);
  else
    output = run<itk::CurvatureFlowImageFilter<FloatImage<Dim>, FloatImage<Dim>>, Dim>(input, p, time_step, work_units);
  const float* first = output->GetBufferPointer();
  std::copy(first, first + output->GetPixelContainer()->Size(), out);
}

}  // namespace

void runItkCurvatureFlow(const float* in, float* out, unsigned dims, const int64_t* size, const double* spacing_mm,
                         const SmoothingParams& params, double time_step, unsigned work_units) {
  if (dims == 2)
    smooth<2>(in, out, size, spacing_mm, params, time_step, work_units);
  else
    smooth<3>(in, out, size, spacing_mm, params, time_step, work_units);
}

}  // namespace osteon::segmentation::detail
